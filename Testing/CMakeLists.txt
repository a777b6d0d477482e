add_subdirectory(Cxx)
add_subdirectory(Benchmarks)

# Python tests run with Debian's interpreter, on the build tree's package.
if (ILLUSTRATION_WRAP_PYTHON)
  set(_pyenv
    "PYTHONPATH=${CMAKE_BINARY_DIR}/${ILLUSTRATION_PYTHON_DESTINATION}"
    "LD_LIBRARY_PATH=${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
  add_test(NAME TestPythonPipeline
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPythonPipeline.py")
  add_test(NAME TestIllustrateCLI
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestIllustrateCLI.py"
      "$<TARGET_FILE:illustrate>" "${ILLUSTRATION_DATA_DIR}"
      "${PROJECT_SOURCE_DIR}/Examples/Data/foot_bones_26.ply")
  set_tests_properties(TestPythonPipeline TestIllustrateCLI PROPERTIES
    ENVIRONMENT "${_pyenv}" TIMEOUT 300)
endif ()
