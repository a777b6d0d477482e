vtk_add_test_cxx(vtkIllustrationStylizationCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestIllustrativeEffects.cxx
  TestLineStyles.cxx
  TestPieces.cxx
  TestStylizationMisuse.cxx)
vtk_test_cxx_executable(vtkIllustrationStylizationCxxTests tests DISABLE_FLOATING_POINT_EXCEPTIONS)
include("${PROJECT_SOURCE_DIR}/Testing/Cxx/IllustrationTesting.cmake")
illustration_test_driver(vtkIllustrationStylizationCxxTests)
