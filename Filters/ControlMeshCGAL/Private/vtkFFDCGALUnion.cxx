// SPDX-License-Identifier: BSD-3-Clause
// The CGAL side of vtkFFDBooleanUnion: input checks, corefinement union on exact
// constructions, rounding to doubles and the removal of the slivers along the intersection
// curve.

#include "vtkFFDCGALDefects.h"
#include "vtkFFDCGALMeshing.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Edge_collapse_visitor_base.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_normal_change_filter.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Edge_length_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Edge_length_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

namespace
{
namespace PMP = CGAL::Polygon_mesh_processing;
namespace SMS = CGAL::Surface_mesh_simplification;
using ExactKernel = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactMesh = CGAL::Surface_mesh<ExactKernel::Point_3>;
using Kernel = vtkFFDCGALMeshing::DoubleKernel;
using DoubleMesh = vtkFFDCGALMeshing::DoubleMesh;

std::size_t CountBorderEdges(const ExactMesh& mesh)
{
  std::size_t count = 0;
  for (auto h : mesh.halfedges())
  {
    count += mesh.is_border(h) ? 1 : 0;
  }
  return count;
}

/// `input` as a closed, triangulated, outward-oriented exact Surface_mesh, or false with the
/// reason in `error` (naming the input as `name`).
bool Prepare(const vtkFFDCGALMeshing::Mesh& input, const std::string& name, ExactMesh& mesh,
  std::string& error, std::vector<std::string>& warnings)
{
  std::ostringstream text;
  if (input.Faces.empty())
  {
    text << name << " has no polygons";
    error = text.str();
    return false;
  }
  const vtkIdType pointCount = static_cast<vtkIdType>(input.Points.size());
  std::vector<std::vector<std::size_t>> polygons;
  polygons.reserve(input.Faces.size());
  std::map<std::pair<vtkIdType, vtkIdType>, int> edgeUse;
  for (std::size_t f = 0; f < input.Faces.size(); ++f)
  {
    const auto& face = input.Faces[f];
    std::set<vtkIdType> distinct(face.begin(), face.end());
    if (face.size() < 3 || distinct.size() != face.size())
    {
      text << name << ": face " << f << " has " << distinct.size() << " distinct points of "
           << face.size() << " (a face needs three or more different points)";
      error = text.str();
      return false;
    }
    std::vector<std::size_t> polygon;
    for (std::size_t k = 0; k < face.size(); ++k)
    {
      const vtkIdType a = face[k], b = face[(k + 1) % face.size()];
      if (a < 0 || a >= pointCount)
      {
        text << name << ": face " << f << " uses point " << a << ", out of range (" << pointCount
             << " points)";
        error = text.str();
        return false;
      }
      if (++edgeUse[std::minmax(a, b)] == 3)
      {
        text << name << ": edge (" << std::min(a, b) << ", " << std::max(a, b)
             << ") is in three or more faces (non-manifold)";
        error = text.str();
        return false;
      }
      polygon.push_back(static_cast<std::size_t>(a));
    }
    polygons.push_back(std::move(polygon));
  }

  std::vector<ExactKernel::Point_3> points;
  points.reserve(input.Points.size());
  for (const auto& p : input.Points)
  {
    points.emplace_back(p[0], p[1], p[2]);
  }
  PMP::remove_isolated_points_in_polygon_soup(points, polygons);
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons))
  {
    // Inconsistent orientation, or separate fans of faces meeting at a point (bow tie).
    const std::size_t before = points.size();
    if (!PMP::orient_polygon_soup(points, polygons) || points.size() != before)
    {
      text << name
           << " is not a manifold surface: separate fans of faces meet at a point (bow tie), "
              "or the face orientations cannot be made consistent";
      error = text.str();
      return false;
    }
    warnings.push_back(name + ": flipped faces to make the orientation consistent");
  }
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);

  if (!PMP::triangulate_faces(mesh))
  {
    error = name + ": a polygon could not be triangulated";
    return false;
  }
  const std::size_t border = CountBorderEdges(mesh);
  if (border > 0)
  {
    text << name << " is not closed: " << border
         << " boundary edges (a union needs closed surfaces; are the points of neighbouring "
            "faces shared?)";
    error = text.str();
    return false;
  }
  std::vector<ExactMesh::Face_index> degenerate;
  PMP::degenerate_faces(mesh, std::back_inserter(degenerate));
  if (!degenerate.empty())
  {
    text << name << " has " << degenerate.size()
         << " degenerate (zero-area) triangles after triangulation";
    error = text.str();
    return false;
  }
  if (PMP::does_self_intersect(mesh))
  {
    std::vector<std::pair<ExactMesh::Face_index, ExactMesh::Face_index>> pairs;
    PMP::self_intersections(mesh, std::back_inserter(pairs));
    text << name << " intersects itself (" << pairs.size()
         << " pairs of triangles intersect; a union needs surfaces without self-intersections)";
    error = text.str();
    return false;
  }
  if (!PMP::does_bound_a_volume(mesh))
  {
    PMP::orient_to_bound_a_volume(mesh);
    warnings.push_back(name + ": reoriented its faces outward");
  }
  return true;
}

/// Median edge length of the (triangulated) inputs: the scale of a sliver's short edge.
double MedianEdgeLength(const ExactMesh& a, const ExactMesh& b)
{
  std::vector<double> lengths;
  for (const ExactMesh* mesh : { &a, &b })
  {
    for (auto e : mesh->edges())
    {
      const auto& p = mesh->point(mesh->source(mesh->halfedge(e)));
      const auto& q = mesh->point(mesh->target(mesh->halfedge(e)));
      lengths.push_back(std::sqrt(CGAL::to_double(CGAL::squared_distance(p, q))));
    }
  }
  if (lengths.empty())
  {
    return 0.0;
  }
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  return lengths[lengths.size() / 2];
}

// Sliver removal. Corefinement cuts every triangle the intersection curve crosses, and where
// the curve passes close to an input vertex or edge, or crosses two input edges close
// together, the pieces are slivers: needles (a very short edge) and caps (an angle near 180
// degrees). They are removed without moving the curve or anything away from it:
// 1. needles: edges shorter than SliverFraction x the median input edge length, with at least
//    one end on the curve, are collapsed onto that end (shortest first, CGAL's edge_collapse,
//    refusing fold-overs), so the curve vertices stay where corefinement put them;
// 2. caps: the edge opposite an angle above 160 degrees is flipped when that raises the
//    smallest angle of the two triangles and keeps them facing the same way.
constexpr double SliverFraction = 0.2;
constexpr double CapAngleCosine = -0.9396926207859084; // cos(160 degrees)
using CurveFlags = DoubleMesh::Property_map<DoubleMesh::Vertex_index, bool>;

/// Places a collapse on the end that lies on the curve; edges off the curve are not collapsed.
struct KeepCurvePlacement
{
  CurveFlags Curve;
  template <typename Profile>
  boost::optional<typename Profile::Point> operator()(const Profile& profile) const
  {
    if (this->Curve[profile.v0()])
    {
      return profile.p0();
    }
    if (this->Curve[profile.v1()])
    {
      return profile.p1();
    }
    return boost::none;
  }
};

using VertexPair = std::pair<DoubleMesh::Vertex_index, DoubleMesh::Vertex_index>;

VertexPair Pair(DoubleMesh::Vertex_index a, DoubleMesh::Vertex_index b)
{
  return a < b ? VertexPair(a, b) : VertexPair(b, a);
}

/// Keeps the curve flag on the vertex that survives a collapse, and the curve edges (as pairs
/// of vertices: edge indices do not survive collapses) on the surviving vertices.
struct KeepCurveVisitor : SMS::Edge_collapse_visitor_base<DoubleMesh>
{
  CurveFlags Curve;
  std::set<VertexPair>* CurveEdges;
  KeepCurveVisitor(CurveFlags curve, std::set<VertexPair>* curveEdges)
    : Curve(curve)
    , CurveEdges(curveEdges)
  {
  }
  template <typename Profile>
  void OnCollapsed(const Profile& profile, DoubleMesh::Vertex_index kept)
  {
    this->Curve[kept] = this->Curve[profile.v0()] || this->Curve[profile.v1()];
    const auto removed = kept == profile.v0() ? profile.v1() : profile.v0();
    std::set<VertexPair> updated;
    for (const VertexPair& edge : *this->CurveEdges)
    {
      const auto a = edge.first == removed ? kept : edge.first;
      const auto b = edge.second == removed ? kept : edge.second;
      if (a != b)
      {
        updated.insert(Pair(a, b));
      }
    }
    this->CurveEdges->swap(updated);
  }
};

double SmallestAngleCosineComplement(
  const Kernel::Point_3& a, const Kernel::Point_3& b, const Kernel::Point_3& c)
{
  // The largest cosine of the three angles (the smallest angle has the largest cosine).
  const Kernel::Point_3* p[3] = { &a, &b, &c };
  double largest = -1.0;
  for (int i = 0; i < 3; ++i)
  {
    const auto u = *p[(i + 1) % 3] - *p[i], v = *p[(i + 2) % 3] - *p[i];
    const double norms = std::sqrt(u.squared_length() * v.squared_length());
    largest = std::max(largest, norms > 0.0 ? (u * v) / norms : 1.0);
  }
  return largest;
}

using EdgeFlags = DoubleMesh::Property_map<DoubleMesh::Edge_index, bool>;

int FlipCaps(DoubleMesh& mesh, EdgeFlags onCurve)
{
  int flips = 0;
  for (int pass = 0; pass < 3; ++pass)
  {
    bool flipped = false;
    for (auto f : mesh.faces())
    {
      for (auto h : mesh.halfedges_around_face(mesh.halfedge(f)))
      {
        // The angle at the corner opposite h: at target(next(h)).
        const auto n = mesh.next(h);
        const auto& apex = mesh.point(mesh.target(n));
        const auto& s = mesh.point(mesh.source(h));
        const auto& t = mesh.point(mesh.target(h));
        const auto u = s - apex, v = t - apex;
        const double norms = std::sqrt(u.squared_length() * v.squared_length());
        if (norms <= 0.0 || (u * v) / norms > CapAngleCosine)
        {
          continue;
        }
        const auto o = mesh.opposite(h);
        if (mesh.is_border(o) || onCurve[mesh.edge(h)])
        {
          continue; // the curve stays as it is
        }
        const auto apexVertex = mesh.target(n);
        const auto otherVertex = mesh.target(mesh.next(o));
        if (apexVertex == otherVertex ||
          mesh.halfedge(apexVertex, otherVertex) != DoubleMesh::null_halfedge())
        {
          continue;
        }
        const auto& other = mesh.point(otherVertex);
        const double before = std::max(
          SmallestAngleCosineComplement(s, t, apex), SmallestAngleCosineComplement(t, s, other));
        const double after = std::max(SmallestAngleCosineComplement(s, other, apex),
          SmallestAngleCosineComplement(t, apex, other));
        const auto oldNormal = CGAL::normal(s, t, apex) + CGAL::normal(t, s, other);
        const bool sameSide = CGAL::normal(s, other, apex) * oldNormal > 0.0 &&
          CGAL::normal(t, apex, other) * oldNormal > 0.0;
        if (after < before && sameSide)
        {
          CGAL::Euler::flip_edge(h, mesh);
          flipped = true;
          ++flips;
          break;
        }
      }
    }
    if (!flipped)
    {
      break;
    }
  }
  return flips;
}

void RemoveSlivers(
  DoubleMesh& mesh, CurveFlags curve, std::set<VertexPair> curveEdges, double medianEdge)
{
  SMS::Edge_length_stop_predicate<double> stop(SliverFraction * medianEdge);
  SMS::edge_collapse(mesh, stop,
    CGAL::parameters::get_cost(SMS::Edge_length_cost<DoubleMesh>())
      .get_placement(KeepCurvePlacement{ curve })
      .filter(SMS::Bounded_normal_change_filter<>())
      .visitor(KeepCurveVisitor(curve, &curveEdges)));
  auto onCurve = mesh.add_property_map<DoubleMesh::Edge_index, bool>("e:ffd_curve", false).first;
  for (const VertexPair& edge : curveEdges)
  {
    const auto h = mesh.halfedge(edge.first, edge.second);
    if (h != DoubleMesh::null_halfedge())
    {
      onCurve[mesh.edge(h)] = true;
    }
  }
  mesh.collect_garbage();
  FlipCaps(mesh, onCurve);
}

using VertexMap = std::map<ExactMesh::Vertex_index, DoubleMesh::Vertex_index>;

/// `exact` rounded to doubles (each coordinate the double nearest the exact value);
/// `vertexOf` maps the vertices.
DoubleMesh Rounded(const ExactMesh& exact, VertexMap& vertexOf)
{
  DoubleMesh mesh;
  for (auto v : exact.vertices())
  {
    const auto& p = exact.point(v);
    vertexOf[v] = mesh.add_vertex(Kernel::Point_3(CGAL::to_double(CGAL::exact(p.x())),
      CGAL::to_double(CGAL::exact(p.y())), CGAL::to_double(CGAL::exact(p.z()))));
  }
  for (auto f : exact.faces())
  {
    std::vector<DoubleMesh::Vertex_index> face;
    for (auto v : exact.vertices_around_face(exact.halfedge(f)))
    {
      face.push_back(vertexOf[v]);
    }
    mesh.add_face(face);
  }
  return mesh;
}
}

bool vtkFFDCGALMeshing::CheckClosed(
  const Mesh& input, const std::string& name, Mesh& result, Messages& report)
{
  try
  {
    ExactMesh exact;
    if (!Prepare(input, name, exact, report.Error, report.Warnings))
    {
      return false;
    }
    VertexMap vertexOf;
    const DoubleMesh mesh = Rounded(exact, vertexOf);
    const std::string defects = Defects(mesh);
    if (!defects.empty())
    {
      report.Error = name + " rounded to double coordinates " + defects;
      return false;
    }
    vtkFFDCGALMeshing::FromSurfaceMesh(mesh, result);
    return true;
  }
  catch (const std::exception& exception)
  {
    report.Error = std::string("CGAL failed checking ") + name + ": " + exception.what();
    return false;
  }
}

bool vtkFFDCGALMeshing::Union(const Mesh& first, const Mesh& second,
  const std::array<std::string, 2>& names, const UnionSettings& settings, Mesh& result,
  UnionReport& report)
{
  try
  {
    ExactMesh a, b;
    if (!Prepare(first, names[0], a, report.Error, report.Warnings) ||
      !Prepare(second, names[1], b, report.Error, report.Warnings))
    {
      return false;
    }
    const double target = MedianEdgeLength(a, b);

    ExactMesh exact;
    auto onCurve = exact.add_property_map<ExactMesh::Edge_index, bool>("e:ffd_curve", false).first;
    if (!PMP::corefine_and_compute_union(a, b, exact, CGAL::parameters::default_values(),
          CGAL::parameters::default_values(), CGAL::parameters::edge_is_constrained_map(onCurve)))
    {
      report.Error = "the union of " + names[0] + " and " + names[1] +
        " is not a manifold surface (the inputs touch along an edge or at a point without "
        "overlapping); move one of them";
      return false;
    }

    // Round the exact result to doubles, keeping which edges lie on the intersection curve.
    VertexMap vertexOf;
    DoubleMesh mesh = Rounded(exact, vertexOf);
    std::set<DoubleMesh::Vertex_index> curveVertices;
    std::set<VertexPair> curveEdges;
    for (auto e : exact.edges())
    {
      if (!onCurve[e])
      {
        continue;
      }
      const auto h = exact.halfedge(e);
      const auto s = vertexOf[exact.source(h)], t = vertexOf[exact.target(h)];
      const auto dh = mesh.halfedge(s, t);
      if (dh != DoubleMesh::null_halfedge())
      {
        ++report.IntersectionEdges;
        curveEdges.insert(Pair(s, t));
        curveVertices.insert(s);
        curveVertices.insert(t);
      }
    }

    const std::string defects = Defects(mesh);
    if (!settings.RemoveSlivers || curveVertices.empty() || target <= 0.0)
    {
      if (!defects.empty())
      {
        report.Error = "the union rounded to double coordinates " + defects;
        return false;
      }
      vtkFFDCGALMeshing::FromSurfaceMesh(mesh, result);
      return true;
    }

    DoubleMesh cleaned = mesh;
    auto flags =
      cleaned.add_property_map<DoubleMesh::Vertex_index, bool>("v:ffd_curve", false).first;
    for (auto v : curveVertices)
    {
      flags[v] = true;
    }
    RemoveSlivers(cleaned, flags, curveEdges, target);
    const std::string cleanedDefects = Defects(cleaned);
    if (cleanedDefects.empty())
    {
      report.CollapsedVertices = static_cast<vtkIdType>(mesh.number_of_vertices()) -
        static_cast<vtkIdType>(cleaned.number_of_vertices());
      vtkFFDCGALMeshing::FromSurfaceMesh(cleaned, result);
      return true;
    }
    if (!defects.empty())
    {
      report.Error = "the union rounded to double coordinates " + defects;
      return false;
    }
    report.Warnings.push_back(
      "the union without slivers " + cleanedDefects + "; kept the union with its slivers");
    vtkFFDCGALMeshing::FromSurfaceMesh(mesh, result);
    return true;
  }
  catch (const std::exception& exception)
  {
    report.Error = std::string("CGAL failed computing the union: ") + exception.what();
    return false;
  }
}
