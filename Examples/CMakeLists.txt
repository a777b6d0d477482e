add_subdirectory(illustrate)

# A minimal C++ pipeline (see Docs/UserGuide.md).
add_executable(DrawMesh Cxx/DrawMesh.cxx)
target_link_libraries(DrawMesh
  PRIVATE Illustration::Core Illustration::Lines Illustration::Stylization Illustration::Drawing VTK::CommonCore VTK::IOPLY VTK::RenderingCore)

# A mesh and a scene document: the library's reader and stages (see Docs/UserGuide.md).
add_executable(DrawScene Cxx/DrawScene.cxx)
target_link_libraries(DrawScene
  PRIVATE Illustration::Core Illustration::Lines Illustration::Stylization Illustration::SceneIO
    Illustration::Drawing VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore)
