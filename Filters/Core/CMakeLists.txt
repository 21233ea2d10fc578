# SPDX-License-Identifier: BSD-3-Clause
# SubdivisionFFD::Filters: the control surface, binding, deformation and control-point moves,
# on OpenSubdiv, Embree and Eigen (the volume binding's sparse Cholesky).
set(classes
  vtkFFDAdaptiveRefine
  vtkFFDBind
  vtkFFDBindingKind
  vtkFFDControlSurface
  vtkFFDDeform
  vtkFFDFreeFormDeformation
  vtkFFDMoveControlPoints
  vtkFFDSurfaceInputAlgorithm)

# Private helpers, plain C++ in Private/: OpenSubdiv and Embree types stay in there, never in
# the public, wrapped headers.
set(private_classes
  vtkFFDAnchorIndex
  vtkFFDBindingArrays
  vtkFFDBlendedBinding
  vtkFFDBlendedDeformation
  vtkFFDBlendedLimit
  vtkFFDButterflyRefinement
  vtkFFDChangedIds
  vtkFFDDooSabinRefinement
  vtkFFDEmptyOnFailurePipeline
  vtkFFDGridMultigrid
  vtkFFDHarmonicField
  vtkFFDLimitBinding
  vtkFFDLimitPatches
  vtkFFDLocalFrame
  vtkFFDLocalPlacement
  vtkFFDLocalSurfaceUpdate
  vtkFFDOwnedFilterMessages
  vtkFFDPipelineRequests
  vtkFFDRefinementForest
  vtkFFDSelectedPoints
  vtkFFDSparseRows
  vtkFFDSubdivisionStencils
  vtkFFDSurfaceLocator
  vtkFFDSurfacePatches
  vtkFFDThreading
  vtkFFDTricubicRead
  vtkFFDVolumeBinding
  vtkFFDVolumeDeformation
  vtkFFDVolumeLattice)
set(private_sources ${private_classes})
list(TRANSFORM private_sources PREPEND "Private/")
list(TRANSFORM private_sources APPEND ".cxx")
set(private_headers ${private_classes} vtkFFDAvailableMemory vtkFFDCheckedTriangles
  vtkFFDBindingLayouts vtkFFDCheckedWeights vtkFFDHorner vtkFFDLimitFrame vtkFFDRecycledArray)
list(TRANSFORM private_headers PREPEND "Private/")
list(TRANSFORM private_headers APPEND ".h")

vtk_module_add_module(SubdivisionFFD::Filters
  CLASSES         ${classes}
  SOURCES         ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_include(SubdivisionFFD::Filters
  PRIVATE
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Private>"
    # The control-mesh topology of SubdivisionFFD::ControlMesh (a private dependency).
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/../ControlMesh/Private>")
vtk_module_link(SubdivisionFFD::Filters
  PRIVATE
    OpenSubdiv::osdCPU
    embree
    Eigen3::Eigen
    TBB::tbb)
