# Benchmark programs (not run by ctest): see Docs/UserGuide.md, "Performance".
if (ILLUSTRATION_BUILD_BENCHMARKS)
  add_executable(BenchmarkPipeline BenchmarkPipeline.cxx)
  target_link_libraries(BenchmarkPipeline
    PRIVATE
      Illustration::Core
    Illustration::Lines
    Illustration::Stylization
      Illustration::Drawing
      VTK::CommonCore
      VTK::FiltersCore
      VTK::FiltersModeling
      VTK::IOPLY)
  target_compile_definitions(BenchmarkPipeline PRIVATE "ILLUSTRATION_DATA_DIR=\"${ILLUSTRATION_DATA_DIR}\"")
  add_executable(BenchmarkEffects BenchmarkEffects.cxx)
  target_link_libraries(BenchmarkEffects
    PRIVATE Illustration::Core Illustration::Lines Illustration::Stylization Illustration::Drawing VTK::CommonCore VTK::RenderingCore)
endif ()
