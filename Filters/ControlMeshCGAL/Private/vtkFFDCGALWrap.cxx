// SPDX-License-Identifier: BSD-3-Clause
// The CGAL side of vtkFFDAutoControlMesh: alpha wrap of triangles and points, edge-collapse
// simplification to a vertex count, checks, and the distance from the object to the result.

#include "vtkFFDCGALDefects.h"
#include "vtkFFDCGALMeshing.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_normal_change_filter.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <CGAL/alpha_wrap_3.h>

#ifdef CGAL_EIGEN3_ENABLED
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_plane_policies.h>
#else
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_placement.h>
#endif

#include <cmath>
#include <map>
#include <sstream>

namespace
{
namespace PMP = CGAL::Polygon_mesh_processing;
namespace SMS = CGAL::Surface_mesh_simplification;
using Kernel = vtkFFDCGALMeshing::DoubleKernel;
using Point = Kernel::Point_3;
using SurfaceMesh = vtkFFDCGALMeshing::DoubleMesh;
using vtkFFDCGALMeshing::Defects;

// The alpha-wrap oracles stacked: points on top of triangles, so that one wrap encloses both.
// (CGAL 5.5 offers the two separately in alpha_wrap_3; the stack is its own internal design.)
using TriangleOracle = CGAL::Alpha_wraps_3::internal::Triangle_soup_oracle<Kernel>;
using MixedOracle = CGAL::Alpha_wraps_3::internal::Point_set_oracle<Kernel, TriangleOracle>;
using Wrapper = CGAL::Alpha_wraps_3::internal::Alpha_wrap_3<MixedOracle>;

/// Stops the edge collapses once the mesh has `Target` vertices.
struct VertexCountStop
{
  const SurfaceMesh* Mesh;
  std::size_t Target;
  template <typename Cost, typename Profile>
  bool operator()(const Cost&, const Profile&, std::size_t, std::size_t) const
  {
    return this->Mesh->number_of_vertices() <= this->Target;
  }
};

void Simplify(SurfaceMesh& mesh, std::size_t target)
{
  const VertexCountStop stop{ &mesh, target };
  // The filter refuses collapses that turn a triangle's normal by more than 90 degrees
  // (fold-overs), which would tangle the coarse mesh.
  const SMS::Bounded_normal_change_filter<> filter;
#ifdef CGAL_EIGEN3_ENABLED
  // Garland-Heckbert quadrics: each vertex lands near the planes of the faces it replaces, so
  // the coarse mesh keeps flat sides and sharp features of the wrap.
  SMS::GarlandHeckbert_plane_policies<SurfaceMesh, Kernel> policies(mesh);
  SMS::edge_collapse(mesh, stop,
    CGAL::parameters::get_cost(policies.get_cost())
      .get_placement(policies.get_placement())
      .filter(filter));
#else
  SMS::edge_collapse(mesh, stop,
    CGAL::parameters::get_cost(SMS::LindstromTurk_cost<SurfaceMesh>())
      .get_placement(SMS::LindstromTurk_placement<SurfaceMesh>())
      .filter(filter));
#endif
  mesh.collect_garbage();
}

/// Distance from the object's points to `mesh`, and how many are outside its volume.
void MeasureObject(const vtkFFDCGALMeshing::WrapInput& input, const SurfaceMesh& mesh,
  vtkFFDCGALMeshing::WrapReport& report)
{
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<SurfaceMesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
  Tree tree(faces(mesh).first, faces(mesh).second, mesh);
  tree.accelerate_distance_queries();
  const CGAL::Side_of_triangle_mesh<SurfaceMesh, Kernel> side(tree);
  double worst = 0.0;
  vtkIdType outside = 0;
  for (const auto& p : input.ObjectPoints.empty() ? input.Points : input.ObjectPoints)
  {
    const Point point(p[0], p[1], p[2]);
    worst = std::max(worst, tree.squared_distance(point));
    outside += side(point) == CGAL::ON_UNBOUNDED_SIDE ? 1 : 0;
  }
  report.ObjectDistance = std::sqrt(worst);
  report.PointsOutside = outside;
}

}

bool vtkFFDCGALMeshing::Wrap(
  const WrapInput& input, const WrapSettings& settings, Mesh& result, WrapReport& report)
{
  try
  {
    std::vector<Point> points;
    points.reserve(input.Points.size());
    for (const auto& p : input.Points)
    {
      points.emplace_back(p[0], p[1], p[2]);
    }
    std::vector<Point> loose;
    loose.reserve(input.LoosePoints.size());
    for (vtkIdType id : input.LoosePoints)
    {
      loose.push_back(points[static_cast<std::size_t>(id)]);
    }

    // Attempts with alpha doubling: a larger alpha fills narrow gaps and thin holes, so the
    // wrap has fewer handles and simplifies further without tangling.
    SurfaceMesh best;
    WrapReport bestReport;
    bool haveBest = false;
    std::string lastProblem;
    double alpha = settings.Alpha;
    for (int attempt = 1; attempt <= settings.MaximumAttempts; ++attempt, alpha *= 2.0)
    {
      report.Attempts = attempt;
      MixedOracle oracle{ TriangleOracle(alpha, Kernel()) };
      oracle.base().add_triangle_soup(points, input.Triangles);
      oracle.add_point_set(loose);
      if (!oracle.do_call())
      {
        report.Error = "the object has neither triangles nor points to wrap";
        return false;
      }
      SurfaceMesh mesh;
      Wrapper wrapper(oracle);
      wrapper(alpha, settings.Offset, mesh);
      const vtkIdType wrapVertices = static_cast<vtkIdType>(mesh.number_of_vertices());
      bool selfIntersecting = false;
      std::string problem = Defects(mesh, selfIntersecting);
      if (!problem.empty())
      {
        std::ostringstream text;
        text << "the alpha wrap (alpha " << alpha << ") " << problem;
        lastProblem = text.str();
        continue;
      }
      if (settings.SingleComponent)
      {
        std::vector<std::size_t> component(mesh.number_of_faces());
        const std::size_t components =
          PMP::connected_components(mesh, CGAL::make_property_map(component));
        if (components > 1)
        {
          std::ostringstream text;
          text << "the alpha wrap (alpha " << alpha << ") has " << components
               << " components, not one";
          lastProblem = text.str();
          continue;
        }
      }
      Simplify(mesh, static_cast<std::size_t>(settings.TargetVertexCount));
      const vtkIdType vertices = static_cast<vtkIdType>(mesh.number_of_vertices());
      problem = Defects(mesh, selfIntersecting);
      std::ostringstream text;
      text << "the wrap with alpha " << alpha << " (" << wrapVertices << " vertices) simplified to "
           << vertices << " vertices ";
      if (vertices > settings.TargetVertexCount)
      {
        text << "could not get down to " << settings.TargetVertexCount
             << " vertices (its handles or components need more)";
        lastProblem = text.str();
        continue;
      }
      if (!problem.empty() && !selfIntersecting)
      {
        lastProblem = text.str() + problem;
        continue;
      }

      WrapReport candidate;
      candidate.Alpha = alpha;
      candidate.WrapVertexCount = wrapVertices;
      std::vector<std::size_t> component(mesh.number_of_faces());
      candidate.Components =
        static_cast<int>(PMP::connected_components(mesh, CGAL::make_property_map(component)));
      candidate.EulerCharacteristic = static_cast<int>(mesh.number_of_vertices()) -
        static_cast<int>(mesh.number_of_edges()) + static_cast<int>(mesh.number_of_faces());
      if (!selfIntersecting)
      {
        best = std::move(mesh);
        bestReport = candidate;
        haveBest = true;
        break;
      }
      // Self-intersecting but otherwise fine: kept only if no later attempt does better.
      lastProblem = text.str() + problem;
      if (!haveBest)
      {
        best = std::move(mesh);
        bestReport = candidate;
        haveBest = true;
        bestReport.Warnings.push_back(lastProblem);
      }
    }
    if (!haveBest)
    {
      std::ostringstream text;
      text << "no closed manifold control mesh of at most " << settings.TargetVertexCount
           << " vertices after " << report.Attempts << " attempts: " << lastProblem
           << "; raise TargetVertexCount or RelativeAlpha";
      report.Error = text.str();
      return false;
    }
    bool selfIntersecting = false;
    Defects(best, selfIntersecting);
    report.Alpha = bestReport.Alpha;
    report.WrapVertexCount = bestReport.WrapVertexCount;
    report.Components = bestReport.Components;
    report.EulerCharacteristic = bestReport.EulerCharacteristic;
    if (selfIntersecting)
    {
      report.Warnings.push_back(
        "every attempt gave a self-intersecting mesh; the first is output (" +
        bestReport.Warnings.front() + "); raise TargetVertexCount or RelativeAlpha");
    }
    MeasureObject(input, best, report);
    vtkFFDCGALMeshing::FromSurfaceMesh(best, result);
    return true;
  }
  catch (const std::exception& exception)
  {
    report.Error = std::string("CGAL failed wrapping the object: ") + exception.what();
    return false;
  }
}
