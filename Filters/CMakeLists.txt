set(classes
  vtkFFDAutoControlMesh
  vtkFFDBind
  vtkFFDBooleanUnion
  vtkFFDCheckControlMesh
  vtkFFDControlSurface
  vtkFFDDeform
  vtkFFDExtrudeFaces
  vtkFFDMoveControlPoints
  vtkFFDPrimitiveControlMesh
  vtkFFDRevolutionControlMesh
  vtkFFDSurfaceInputAlgorithm
  vtkFFDSweepControlMesh)

# Private helpers: plain C++ (OpenSubdiv, Embree and CGAL types stay in here,
# never in the public, wrapped headers).
set(private_sources
  vtkFFDBindingArrays.cxx
  vtkFFDButterflyRefinement.cxx
  vtkFFDCGALMeshing.cxx
  vtkFFDCGALUnion.cxx
  vtkFFDCGALWrap.cxx
  vtkFFDControlMeshBuilder.cxx
  vtkFFDControlMeshTopology.cxx
  vtkFFDDooSabinRefinement.cxx
  vtkFFDEmptyOnFailurePipeline.cxx
  vtkFFDLocalFrame.cxx
  vtkFFDSparseRows.cxx
  vtkFFDSubdivisionStencils.cxx
  vtkFFDSurfaceLocator.cxx
  vtkFFDThreading.cxx)
set(private_headers
  vtkFFDBindingArrays.h
  vtkFFDButterflyRefinement.h
  vtkFFDCGALMeshing.h
  vtkFFDControlMeshBuilder.h
  vtkFFDControlMeshTopology.h
  vtkFFDDooSabinRefinement.h
  vtkFFDEmptyOnFailurePipeline.h
  vtkFFDLocalFrame.h
  vtkFFDPolygons.h
  vtkFFDRecycledArray.h
  vtkFFDSparseRows.h
  vtkFFDSubdivisionStencils.h
  vtkFFDSurfaceLocator.h
  vtkFFDThreading.h)

vtk_module_add_module(SubdivisionFFD::Filters
  CLASSES         ${classes}
  SOURCES         ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(SubdivisionFFD::Filters
  PRIVATE
    OpenSubdiv::osdCPU
    embree
    CGAL::CGAL)

# The control-mesh tools (vtkFFDBooleanUnion, vtkFFDAutoControlMesh) use CGAL (found by the top
# CMakeLists.txt). Its Garland-Heckbert simplification needs Eigen; without Eigen the automatic
# control mesh falls back to Lindstrom-Turk.
find_package(Eigen3 3.1.0 QUIET)
include(CGAL_Eigen3_support)
if (TARGET CGAL::Eigen3_support)
  vtk_module_link(SubdivisionFFD::Filters PRIVATE CGAL::Eigen3_support)
endif ()
