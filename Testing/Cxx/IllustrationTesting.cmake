# Shared set-up of the modules' C++ test drivers (included by <module>/Testing/Cxx):
# the tests' helper header and the shared data folder (../shared/data by default, or the
# environment variable ILLUSTRATION_DATA_DIR at run time).
function (illustration_test_driver exename)
  target_include_directories("${exename}" PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cxx")
  target_compile_definitions("${exename}"
    PRIVATE "ILLUSTRATION_DATA_DIR=\"${ILLUSTRATION_DATA_DIR}\"")
endfunction ()
