vtk_add_test_cxx(vtkIllustrationCoreCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestIllustrationView.cxx
  TestKeyframeTrack.cxx
  TestObjectHierarchy.cxx)
vtk_test_cxx_executable(vtkIllustrationCoreCxxTests tests DISABLE_FLOATING_POINT_EXCEPTIONS)
include("${PROJECT_SOURCE_DIR}/Testing/Cxx/IllustrationTesting.cmake")
illustration_test_driver(vtkIllustrationCoreCxxTests)
