set(classes
  vtkConnectedPartsFilter
  vtkEmbreeOccluderLocator
  vtkFeatureLineChainer
  vtkFeatureLineExtractor
  vtkLineVisibilityFilter
  vtkSceneSurfaceFilter)

vtk_module_add_module(Illustration::Lines
  CLASSES ${classes}
  SOURCES vtkIllustrationFaceNormal.cxx vtkIllustrationRayRegion.cxx vtkSurfaceCurvature.cxx
    vtkSurfaceIntersections.cxx
  PRIVATE_HEADERS vtkIllustrationFaceNormal.h vtkIllustrationRayRegion.h
    vtkIllustrationTriangulate.h vtkSurfaceCurvature.h vtkSurfaceIntersections.h)
vtk_module_link(Illustration::Lines PRIVATE embree)
