# C++ tests: each program asserts facts and exits non-zero on failure (77: skipped).
set(ILLUSTRATION_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
  "Folder of the shared test meshes (see its SOURCES.md)")

set(illustration_cxx_tests
  TestChainer
  TestCubeFeatureLines
  TestIllustrativeEffects
  TestLineDrawingWriter
  TestLineStyles
  TestPieces
  TestRealMeshes
  TestSphereBehindBox
  TestVisibilityOracle)

foreach (name IN LISTS illustration_cxx_tests)
  add_executable(${name} ${name}.cxx)
  target_link_libraries(${name}
    PRIVATE
      Illustration::Filters
      Illustration::Rendering
      VTK::CommonCore
      VTK::CommonDataModel
      VTK::FiltersCore
      VTK::FiltersSources
      VTK::CommonDataModel
      VTK::IOGeometry
      VTK::IOPLY
      OpenImageIO::OpenImageIO)
  target_compile_definitions(${name} PRIVATE "ILLUSTRATION_DATA_DIR=\"${ILLUSTRATION_DATA_DIR}\"")
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach ()
