// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDVolumeLattice
 * @brief   The regular grid of a volume binding: its nodes, which of them lie deep inside the
 *          control surface, and how it is stored in field data (private).
 *
 * A volume binding (vtkFFDBindingKind::VOLUME) moves an object with a displacement field
 * sampled on a regular grid of cubic cells over the control surface. Place() puts the grid over
 * the surface's bounds, its longest side cut into `resolution - 1` cells, with `padding` more
 * cells on every side so that a cubic B-spline read has its 4 x 4 x 4 nodes everywhere the
 * surface reaches. The grid depends on the surface only, never on the object, so the pieces of
 * a distributed object share it node for node.
 *
 * ClassifyDeep() marks the nodes that lie inside the closed surface and farther than a band
 * from it: their displacement is the harmonic extension of the others' (vtkFFDHarmonicField).
 * Inside is decided by the parity of surface crossings along the grid line through the node,
 * on the lines of all three axes, and two votes of three win: a line that grazes an edge or a
 * vertex miscounts on that axis only. Crossings of an edge shared by two triangles are counted
 * once (a tie on the edge belongs to one side of it, decided on the edge's own numbers).
 *
 * Write() and Read() keep the grid in field data (`FFDVolumeGrid`: origin, spacing, node
 * counts) so that a saved binding needs nothing else to be read back.
 */

#ifndef vtkFFDVolumeLattice_h
#define vtkFFDVolumeLattice_h

#include "vtkType.h"

#include <string>
#include <vector>

class vtkDataObject;
class vtkFFDSurfaceLocator;
class vtkPolyData;

class vtkFFDVolumeLattice
{
public:
  /** Field array of the grid: origin (3), spacing, node counts (3). */
  static const char* const GridName;

  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Spacing = 1.0;
  int Dimensions[3] = { 0, 0, 0 };

  /** Cover `bounds` (xmin, xmax, ...): longest side `resolution - 1` cells, `padding` more. */
  void Place(const double bounds[6], int resolution, int padding);

  vtkIdType GetNumberOfNodes() const
  {
    return static_cast<vtkIdType>(this->Dimensions[0]) * this->Dimensions[1] * this->Dimensions[2];
  }
  /** Node (i, j, k)'s id: i varies fastest. */
  vtkIdType GetNodeId(int i, int j, int k) const
  {
    return i + this->Dimensions[0] * (j + static_cast<vtkIdType>(this->Dimensions[1]) * k);
  }
  void GetNode(vtkIdType id, double p[3]) const;

  /**
   * One byte a node: 1 where the node lies inside `surface` (closed, triangles) and farther
   * than `band` spacings from it (`locator` is built on the same triangles), else 0.
   */
  std::vector<unsigned char> ClassifyDeep(
    vtkPolyData* surface, const vtkFFDSurfaceLocator& locator, double band) const;

  void Write(vtkDataObject* data) const;
  /** Read the grid of `data`; the problem, or "" when it is a valid grid. */
  std::string Read(vtkDataObject* data);

private:
  /** Crossing parity of every node along the lines of `axis`: 1 inside, 0 outside. */
  std::vector<unsigned char> InsideAlong(int axis, vtkPolyData* surface) const;
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDVolumeLattice.h
