set(classes
  vtkLineDrawingExporter
  vtkLineDrawingMapper
  vtkLineDrawingWriter)

# The writer builds layers of strokes (vtkLineDrawingLayers) and hands them to a back
# end: SVG (vtkLineDrawingSVG) or Cairo for PDF, EPS and raster (vtkLineDrawingCairo),
# whose pixels libpng and libtiff encode (vtkLineDrawingRaster).
set(private_sources
  vtkLineDrawingCairo.cxx
  vtkLineDrawingLabels.cxx
  vtkLineDrawingLayers.cxx
  vtkLineDrawingRaster.cxx
  vtkLineDrawingSVG.cxx)
set(private_headers
  vtkLineDrawingLayers.h)

vtk_module_add_module(Illustration::Drawing
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(Illustration::Drawing
  PRIVATE
    PkgConfig::CAIRO
    PNG::PNG
    TIFF::TIFF
    ${CMAKE_DL_LIBS})

# Animated GIFs through OpenImageIO, loaded on demand by vtkLineDrawingWriter (see
# vtkIllustrationRasterIO.cxx): OpenImageIO's ~260 libraries would otherwise cost every
# process 0.4 s of start-up. The plug-in lives beside the module's library.
add_library(vtkIllustrationRasterIO MODULE vtkIllustrationRasterIO.cxx)
target_link_libraries(vtkIllustrationRasterIO PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(vtkIllustrationRasterIO PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
install(TARGETS vtkIllustrationRasterIO LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
add_dependencies(Drawing vtkIllustrationRasterIO)
