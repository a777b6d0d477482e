set(classes
  vtkLineDrawingWriter)

vtk_module_add_module(Illustration::Drawing
  CLASSES ${classes})
vtk_module_link(Illustration::Drawing
  PRIVATE
    PkgConfig::CAIRO
    ${CMAKE_DL_LIBS})

# Raster output through OpenImageIO, loaded on demand by vtkLineDrawingWriter (see
# vtkIllustrationRasterIO.cxx): OpenImageIO's ~260 libraries would otherwise cost every
# process 0.4 s of start-up. The plug-in lives beside the module's library.
add_library(vtkIllustrationRasterIO MODULE vtkIllustrationRasterIO.cxx)
target_link_libraries(vtkIllustrationRasterIO PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(vtkIllustrationRasterIO PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
install(TARGETS vtkIllustrationRasterIO LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
add_dependencies(Drawing vtkIllustrationRasterIO)
