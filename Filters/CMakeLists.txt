set(classes
  vtkBoxEffect
  vtkCameraEffect
  vtkDepthCueEffect
  vtkFeatureLineChainer
  vtkFeatureLineExtractor
  vtkIllustrationObjectHierarchy
  vtkIllustrativeEffect
  vtkIllustrativeEffectFilter
  vtkIllustrativeEffectGroup
  vtkImplicitFunctionEffect
  vtkLineStyle
  vtkLineStyleFilter
  vtkLineVisibilityFilter
  vtkLitVolumeEffect
  vtkPlaneSweepEffect
  vtkSphereEffect)

set(headers
  vtkIllustrationArrayNames.h
  vtkIllustrationFiles.h
  vtkIllustrationObjects.h
  vtkIllustrationPieces.h
  vtkIllustrationProjection.h)

vtk_module_add_module(Illustration::Filters
  CLASSES ${classes}
  HEADERS ${headers})
vtk_module_link(Illustration::Filters PRIVATE embree)
