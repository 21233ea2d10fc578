set(classes
  vtkFFDBind
  vtkFFDControlSurface
  vtkFFDDeform
  vtkFFDMoveControlPoints
  vtkFFDSurfaceInputAlgorithm)

# Private helpers: plain C++ (OpenSubdiv, Embree and CGAL types stay in here,
# never in the public, wrapped headers).
set(private_sources
  vtkFFDBindingArrays.cxx
  vtkFFDButterflyRefinement.cxx
  vtkFFDControlMeshTopology.cxx
  vtkFFDDooSabinRefinement.cxx
  vtkFFDLocalFrame.cxx
  vtkFFDSparseRows.cxx
  vtkFFDSubdivisionStencils.cxx
  vtkFFDSurfaceLocator.cxx
  vtkFFDThreading.cxx)
set(private_headers
  vtkFFDBindingArrays.h
  vtkFFDButterflyRefinement.h
  vtkFFDControlMeshTopology.h
  vtkFFDDooSabinRefinement.h
  vtkFFDLocalFrame.h
  vtkFFDPolygons.h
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
    embree)
