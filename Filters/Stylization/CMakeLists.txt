set(classes
  vtkBoxEffect
  vtkCameraEffect
  vtkDepthCueEffect
  vtkIllustrativeEffect
  vtkIllustrativeEffectFilter
  vtkIllustrativeEffectGroup
  vtkImplicitFunctionEffect
  vtkLineStyle
  vtkLineStyleFilter
  vtkLitVolumeEffect
  vtkPlaneSweepEffect
  vtkSphereEffect)

vtk_module_add_module(Illustration::Stylization
  CLASSES ${classes})
