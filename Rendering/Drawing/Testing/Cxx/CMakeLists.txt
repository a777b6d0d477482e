vtk_add_test_cxx(vtkIllustrationDrawingCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestLineDrawingWriter.cxx
  TestPipelineReexecution.cxx)
vtk_test_cxx_executable(vtkIllustrationDrawingCxxTests tests DISABLE_FLOATING_POINT_EXCEPTIONS)
include("${PROJECT_SOURCE_DIR}/Testing/Cxx/IllustrationTesting.cmake")
illustration_test_driver(vtkIllustrationDrawingCxxTests)
target_link_libraries(vtkIllustrationDrawingCxxTests PRIVATE OpenImageIO::OpenImageIO) # reads PNG/TIFF back
