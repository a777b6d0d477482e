# The command-line program `illustrate`: mesh files in, a line drawing out.
add_executable(illustrate
  illustrate.cxx
  IllustrateEffects.cxx
  IllustrateScene.cxx)
target_link_libraries(illustrate
  PRIVATE
    Illustration::Core
    Illustration::Lines
    Illustration::Stylization
    Illustration::Drawing
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonSystem
    VTK::FiltersCore
    VTK::IOCore
    VTK::IOGeometry
    VTK::IOPLY
    VTK::IOXML
    VTK::RenderingCore
    nlohmann_json::nlohmann_json
    TinyGLTF::TinyGLTF)
install(TARGETS illustrate RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
