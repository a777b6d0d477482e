# The ParaView plug-in configuration (ILLUSTRATION_PARAVIEW_PLUGIN=ON): the illustration
# modules built against ParaView's own VTK, wrapped for ParaView's client-server layer,
# and the server-manager XML that makes them filters, effects and a writer in ParaView,
# pvpython and pvbatch. Testing/ParaView holds its tests (pvbatch, serial and MPI).
paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS illustration_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)

# Debian ships ParaView without Qt's development files, which the XML documentation needs.
paraview_plugin_build(
  PLUGINS ${illustration_plugins}
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-5.11/plugins"
  PLUGINS_FILE_NAME "illustration.plugins.xml"
  DISABLE_XML_DOCUMENTATION ON)

if (BUILD_TESTING)
  add_subdirectory("${PROJECT_SOURCE_DIR}/Testing/ParaView" "${CMAKE_BINARY_DIR}/Testing/ParaView")
endif ()
