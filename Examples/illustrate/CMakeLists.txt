# The command-line program `illustrate`: mesh files in, a line drawing out. It parses
# options (IllustrateOptions) and runs the library's classes (IllustrateRender).
add_executable(illustrate
  illustrate.cxx
  IllustrateOptions.cxx
  IllustrateRender.cxx)
target_link_libraries(illustrate
  PRIVATE
    Illustration::Core
    Illustration::Lines
    Illustration::Stylization
    Illustration::SceneIO
    Illustration::Drawing
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonSystem
    VTK::IOXML
    VTK::RenderingCore
    nlohmann_json::nlohmann_json)
install(TARGETS illustrate RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
