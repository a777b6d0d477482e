vtk_add_test_cxx(vtkIllustrationSceneIOCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestAnimation.cxx
  TestGLTFScene.cxx
  TestPLYReader.cxx
  TestSceneDocument.cxx)
vtk_test_cxx_executable(vtkIllustrationSceneIOCxxTests tests DISABLE_FLOATING_POINT_EXCEPTIONS)
include("${PROJECT_SOURCE_DIR}/Testing/Cxx/IllustrationTesting.cmake")
illustration_test_driver(vtkIllustrationSceneIOCxxTests)
target_compile_definitions(vtkIllustrationSceneIOCxxTests
  PRIVATE "ILLUSTRATION_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
# A hang (a reader counting rows that take no bytes) fails by this limit.
set_tests_properties(Illustration::SceneIOCxx-TestPLYReader PROPERTIES TIMEOUT 120)
