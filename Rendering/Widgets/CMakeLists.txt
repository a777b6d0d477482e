set(classes
  vtkEffectWidgetBinding)

vtk_module_add_module(Illustration::Widgets
  CLASSES ${classes})
