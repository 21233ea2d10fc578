// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDHarmonicField.h"

#include "vtkFFDGridMultigrid.h"
#include "vtkFFDVolumeLattice.h"

#include <Eigen/Dense>

namespace
{
// Relative residual of the conjugate gradients, on what the fixed nodes add to their affine fit
// (rigid motions leave nothing there): far below what the eye could notice, 9 iterations on
// issue 26's case against 11 for 1e-10.
constexpr double Tolerance = 1e-8;
constexpr int MaximumIterations = 200;
}

struct vtkFFDHarmonicField::Internals
{
  vtkFFDGridMultigrid Solver;
  std::vector<double> Right, Solution; // 3 a node
  std::vector<vtkIdType> Unknowns;     // node id of each unknown
  std::vector<vtkIdType> FixedOffsets; // per unknown, into FixedNodes
  std::vector<vtkIdType> FixedNodes;   // the fixed neighbours of each unknown
  std::vector<vtkIdType> Fixed;        // every fixed node
  vtkFFDVolumeLattice Lattice;
};

vtkFFDHarmonicField::vtkFFDHarmonicField()
  : Impl(new Internals)
{
}

vtkFFDHarmonicField::~vtkFFDHarmonicField() = default;

vtkIdType vtkFFDHarmonicField::GetNumberOfUnknowns() const
{
  return static_cast<vtkIdType>(this->Impl->Unknowns.size());
}

std::string vtkFFDHarmonicField::Factorize(
  const vtkFFDVolumeLattice& lattice, const unsigned char* deep)
{
  Internals& impl = *this->Impl;
  impl.Unknowns.clear();
  impl.FixedOffsets.assign(1, 0);
  impl.FixedNodes.clear();
  impl.Fixed.clear();
  impl.Lattice = lattice;
  const vtkIdType nodes = lattice.GetNumberOfNodes();
  std::vector<vtkIdType> unknownOf(nodes, -1);
  for (vtkIdType n = 0; n < nodes; ++n)
  {
    if (deep[n])
    {
      unknownOf[n] = static_cast<vtkIdType>(impl.Unknowns.size());
      impl.Unknowns.push_back(n);
    }
    else
    {
      impl.Fixed.push_back(n);
    }
  }
  const int* dims = lattice.Dimensions;
  const vtkIdType stride[3] = { 1, dims[0], static_cast<vtkIdType>(dims[0]) * dims[1] };
  for (const vtkIdType n : impl.Unknowns)
  {
    for (int a = 0; a < 3; ++a)
    {
      for (const vtkIdType neighbour : { n - stride[a], n + stride[a] })
      {
        if (neighbour >= 0 && neighbour < nodes && !deep[neighbour])
        {
          impl.FixedNodes.push_back(neighbour);
        }
      }
    }
    impl.FixedOffsets.push_back(static_cast<vtkIdType>(impl.FixedNodes.size()));
  }
  impl.Right.assign(3 * nodes, 0.0);
  impl.Solution.assign(3 * nodes, 0.0);
  const std::string problem = impl.Solver.Build(dims, deep);
  if (!problem.empty())
  {
    impl.Unknowns.clear();
    return problem;
  }
  return "";
}

namespace
{
/// The node's position relative to the lattice's centre, in spacings, with a 1 for the affine
/// term: a well-conditioned basis for the fit below.
Eigen::Vector4d Basis(const vtkFFDVolumeLattice& lattice, vtkIdType node)
{
  const int* dims = lattice.Dimensions;
  const vtkIdType i = node % dims[0];
  const vtkIdType j = (node / dims[0]) % dims[1];
  const vtkIdType k = node / (static_cast<vtkIdType>(dims[0]) * dims[1]);
  return Eigen::Vector4d(
    i - 0.5 * (dims[0] - 1), j - 0.5 * (dims[1] - 1), k - 0.5 * (dims[2] - 1), 1.0);
}
}

Eigen::Matrix<double, 4, 3> vtkFFDHarmonicField::FitAffine(const double* displacement) const
{
  const Internals& impl = *this->Impl;
  Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
  Eigen::Matrix<double, 4, 3> right = Eigen::Matrix<double, 4, 3>::Zero();
  for (const vtkIdType n : impl.Fixed)
  {
    const Eigen::Vector4d b = Basis(impl.Lattice, n);
    normal += b * b.transpose();
    right +=
      b * Eigen::RowVector3d(displacement[3 * n], displacement[3 * n + 1], displacement[3 * n + 2]);
  }
  return normal.ldlt().solve(right);
}

std::string vtkFFDHarmonicField::Solve(double* displacement)
{
  Internals& impl = *this->Impl;
  const Eigen::Index size = static_cast<Eigen::Index>(impl.Unknowns.size());
  if (size == 0)
  {
    return "";
  }
  // The harmonic extension of an affine field is that field: solve for what the fixed nodes
  // add to their best affine fit, so a rigid motion far from the origin leaves only rounding
  // to the iteration, and add the fit back.
  const Eigen::Matrix<double, 4, 3> affine = this->FitAffine(displacement);
  auto residual = [&](vtkIdType n) -> Eigen::RowVector3d
  {
    return Eigen::RowVector3d(
             displacement[3 * n], displacement[3 * n + 1], displacement[3 * n + 2]) -
      Basis(impl.Lattice, n).transpose() * affine;
  };
  for (Eigen::Index u = 0; u < size; ++u)
  {
    Eigen::RowVector3d sum = Eigen::RowVector3d::Zero();
    for (vtkIdType f = impl.FixedOffsets[u]; f < impl.FixedOffsets[u + 1]; ++f)
    {
      sum += residual(impl.FixedNodes[f]);
    }
    const vtkIdType n = impl.Unknowns[u];
    impl.Right[3 * n] = sum[0];
    impl.Right[3 * n + 1] = sum[1];
    impl.Right[3 * n + 2] = sum[2];
  }
  if (impl.Solver.Solve(impl.Right.data(), impl.Solution.data(), Tolerance, MaximumIterations) < 0)
  {
    return "the harmonic extension into the volume grid did not converge";
  }
  for (Eigen::Index u = 0; u < size; ++u)
  {
    const vtkIdType n = impl.Unknowns[u];
    const Eigen::RowVector3d value =
      Eigen::RowVector3d(impl.Solution[3 * n], impl.Solution[3 * n + 1], impl.Solution[3 * n + 2]) +
      Basis(impl.Lattice, n).transpose() * affine;
    displacement[3 * n] = value[0];
    displacement[3 * n + 1] = value[1];
    displacement[3 * n + 2] = value[2];
  }
  return "";
}
