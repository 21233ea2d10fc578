set(classes
  vtkFFDBind
  vtkFFDControlSurface
  vtkFFDDeform
  vtkFFDSurfaceInputAlgorithm)

# Private helpers: plain C++ (OpenSubdiv, Embree and CGAL types stay in here,
# never in the public, wrapped headers).
set(private_sources
  vtkFFDBindingArrays.cxx
  vtkFFDControlMeshTopology.cxx
  vtkFFDLocalFrame.cxx
  vtkFFDSubdivisionStencils.cxx
  vtkFFDSurfaceLocator.cxx
  vtkFFDThreading.cxx)
set(private_headers
  vtkFFDBindingArrays.h
  vtkFFDControlMeshTopology.h
  vtkFFDLocalFrame.h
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
