add_subdirectory(illustrate)

# A minimal C++ pipeline (see Docs/UserGuide.md).
add_executable(DrawMesh Cxx/DrawMesh.cxx)
target_link_libraries(DrawMesh
  PRIVATE Illustration::Core Illustration::Lines Illustration::Stylization Illustration::Drawing VTK::CommonCore VTK::IOPLY VTK::RenderingCore)
