vtk_add_test_cxx(vtkIllustrationLinesCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestChainer.cxx
  TestLinesMisuse.cxx
  TestOccluderScale.cxx
  TestCubeFeatureLines.cxx
  TestExtractorCache.cxx
  TestFrameCoherence.cxx
  TestLeanSurface.cxx
  TestOccluderCulling.cxx
  TestRealMeshes.cxx
  TestSceneIncremental.cxx
  TestSmoothContourOutline.cxx
  TestSphereBehindBox.cxx
  TestSuggestiveContours.cxx
  TestSurfaceThreads.cxx
  TestSurfaceIntersections.cxx
  TestVisibilityOracle.cxx)
vtk_test_cxx_executable(vtkIllustrationLinesCxxTests tests DISABLE_FLOATING_POINT_EXCEPTIONS)
include("${PROJECT_SOURCE_DIR}/Testing/Cxx/IllustrationTesting.cmake")
illustration_test_driver(vtkIllustrationLinesCxxTests)
target_compile_definitions(vtkIllustrationLinesCxxTests
  PRIVATE "ILLUSTRATION_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
