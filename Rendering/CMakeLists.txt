set(classes
  vtkLineDrawingWriter)

vtk_module_add_module(Illustration::Rendering
  CLASSES ${classes})
vtk_module_link(Illustration::Rendering
  PRIVATE
    PkgConfig::CAIRO
    OpenImageIO::OpenImageIO)
