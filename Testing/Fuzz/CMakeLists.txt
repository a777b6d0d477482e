# Fuzz targets, one per loader as `illustrate` uses it and one for the whole pipeline
# (see Docs/Reliability.md). With ILLUSTRATION_BUILD_FUZZERS (clang) they are libFuzzer
# programs (Testing/Fuzz/run_fuzzers.sh builds and runs them); otherwise each is built
# with a replay main() and ctest runs it on its committed corpus (seeds and every input
# that once failed).
option(ILLUSTRATION_BUILD_FUZZERS "Build libFuzzer targets (clang, -fsanitize=fuzzer)" OFF)
set(_fuzz_targets FuzzMeshReader FuzzGLTFScene FuzzSceneDocument FuzzPipeline)
foreach (_target IN LISTS _fuzz_targets)
  if (ILLUSTRATION_BUILD_FUZZERS)
    add_executable(${_target} ${_target}.cxx)
    target_link_options(${_target} PRIVATE -fsanitize=fuzzer)
  else ()
    add_executable(${_target} ${_target}.cxx FuzzReplay.cxx)
    add_test(NAME ${_target}_corpus
      COMMAND ${_target} "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_target}")
    set_tests_properties(${_target}_corpus PROPERTIES TIMEOUT 300)
  endif ()
  target_link_libraries(${_target}
    PRIVATE
      Illustration::Core Illustration::Lines Illustration::Stylization Illustration::SceneIO
      Illustration::Drawing VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore)
endforeach ()
