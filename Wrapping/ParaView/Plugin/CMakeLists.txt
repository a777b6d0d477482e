# The illustration modules (not Illustration::Widgets: ParaView brings its own widgets,
# placed on the effect proxies by the XML's property groups) and their proxies.
paraview_add_plugin(Illustration
  VERSION "${PROJECT_VERSION}"
  MODULES
    Illustration::Core
    Illustration::Lines
    Illustration::Stylization
    Illustration::SceneIO
    Illustration::Drawing
  MODULE_FILES
    "${PROJECT_SOURCE_DIR}/Filters/Core/vtk.module"
    "${PROJECT_SOURCE_DIR}/Filters/Lines/vtk.module"
    "${PROJECT_SOURCE_DIR}/Filters/Stylization/vtk.module"
    "${PROJECT_SOURCE_DIR}/IO/Scene/vtk.module"
    "${PROJECT_SOURCE_DIR}/Rendering/Drawing/vtk.module"
  MODULE_ARGS
    TEST_DIRECTORY_NAME NONE
  SERVER_MANAGER_XML Illustration.xml
  PYTHON_MODULES illustration.py
  XML_DOCUMENTATION OFF)
