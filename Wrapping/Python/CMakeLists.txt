# Python wrapping of the illustration modules, importable as the package
# `vtkillustration` with Debian's /usr/bin/python3 and python3-vtk9.
vtk_module_python_default_destination(illustration_python_destination)
set(ILLUSTRATION_PYTHON_DESTINATION "${illustration_python_destination}" CACHE INTERNAL "")

vtk_module_wrap_python(
  MODULES ${illustration_modules}
  TARGET Illustration::Python
  INSTALL_EXPORT IllustrationPython
  PYTHON_PACKAGE "vtkillustration"
  MODULE_DESTINATION "${illustration_python_destination}"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/vtkillustration"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  BUILD_STATIC OFF
  INSTALL_HEADERS OFF)

# The wrapper does not write the package's pure-Python files: __init__.py and the
# pipeline helper.
foreach (_py IN ITEMS __init__.py pipeline.py)
  set(_py_out "${CMAKE_BINARY_DIR}/${illustration_python_destination}/vtkillustration/${_py}")
  configure_file("vtkillustration/${_py}" "${_py_out}" COPYONLY)
  install(FILES "${_py_out}" DESTINATION "${illustration_python_destination}/vtkillustration")
endforeach ()
