add_subdirectory(Benchmarks)
add_subdirectory(Fuzz)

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
  # The example commands draw byte-identical SVGs to the committed golden files.
  add_test(NAME TestGoldenDrawings
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestGoldenDrawings.py"
      "$<TARGET_FILE:illustrate>" "$<TARGET_FILE:DrawMesh>" "${ILLUSTRATION_DATA_DIR}"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(TestPythonPipeline TestIllustrateCLI TestGoldenDrawings PROPERTIES
    ENVIRONMENT "${_pyenv}" TIMEOUT 300)
endif ()

# The examples run, and the C++ and Python pipelines draw the same SVG, byte for byte.
add_test(NAME ExampleDrawMeshCxx
  COMMAND DrawMesh "${PROJECT_SOURCE_DIR}/Examples/Data/foot_bones_26.ply" example_cxx.svg
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
if (ILLUSTRATION_WRAP_PYTHON)
  add_test(NAME ExampleDrawMeshPython
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Python/draw_mesh.py"
      "${PROJECT_SOURCE_DIR}/Examples/Data/foot_bones_26.ply" example_py.svg
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  add_test(NAME ExampleDrawMeshSame
    COMMAND "${CMAKE_COMMAND}" -E compare_files example_cxx.svg example_py.svg
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(ExampleDrawMeshPython PROPERTIES ENVIRONMENT "${_pyenv}")
  set_tests_properties(ExampleDrawMeshSame PROPERTIES
    DEPENDS "ExampleDrawMeshCxx;ExampleDrawMeshPython")
endif ()

# One scene document, one drawing: the CLI, the C++ example and the Python example give the
# very same SVG, for effects (foot_joints) and for styles per part (foot_emphasis).
if (ILLUSTRATION_WRAP_PYTHON)
  set(_foot "${PROJECT_SOURCE_DIR}/Examples/Data/foot_bones_26.ply")
  foreach (_case IN ITEMS "Effects/foot_joints" "Styles/foot_emphasis")
    get_filename_component(_name "${_case}" NAME)
    set(_scene "${PROJECT_SOURCE_DIR}/Examples/${_case}.json")
    set(_split)
    if (_case MATCHES "^Styles/")
      set(_split --split-parts)
    endif ()
    add_test(NAME "SceneDocument_${_name}_cli"
      COMMAND illustrate render "${_foot}" ${_split} --effects "${_scene}" -o "${_name}_cli.svg" --quiet
      WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    add_test(NAME "SceneDocument_${_name}_cxx"
      COMMAND DrawScene ${_split} "${_foot}" "${_scene}" "${_name}_cxx.svg"
      WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    add_test(NAME "SceneDocument_${_name}_py"
      COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Python/draw_scene.py" ${_split}
        "${_foot}" "${_scene}" "${_name}_py.svg"
      WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    set_tests_properties("SceneDocument_${_name}_py" PROPERTIES ENVIRONMENT "${_pyenv}")
    add_test(NAME "SceneDocument_${_name}_same"
      COMMAND "${CMAKE_COMMAND}" -E compare_files "${_name}_cli.svg" "${_name}_cxx.svg"
      WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    add_test(NAME "SceneDocument_${_name}_same_py"
      COMMAND "${CMAKE_COMMAND}" -E compare_files "${_name}_cli.svg" "${_name}_py.svg"
      WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    set_tests_properties("SceneDocument_${_name}_same" "SceneDocument_${_name}_same_py" PROPERTIES
      DEPENDS "SceneDocument_${_name}_cli;SceneDocument_${_name}_cxx;SceneDocument_${_name}_py")
  endforeach ()
endif ()

# An animation from Python equals the CLI's, frame for frame (three frames compared).
if (ILLUSTRATION_WRAP_PYTHON)
  set(_reveal "${PROJECT_SOURCE_DIR}/Examples/Animation/foot_reveal.json")
  file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/animation")
  add_test(NAME Animation_foot_reveal_cli
    COMMAND illustrate animate "${_foot}" "${_reveal}" -o "animation/cli_%03d.svg" --quiet
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  add_test(NAME Animation_foot_reveal_py
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Python/animate_scene.py"
      "${_foot}" "${_reveal}" "animation/py_%03d.svg"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(Animation_foot_reveal_py PROPERTIES ENVIRONMENT "${_pyenv}"
    PASS_REGULAR_EXPRESSION "25 frames")
  foreach (_frame IN ITEMS 000 012 024)
    add_test(NAME "Animation_foot_reveal_same_${_frame}"
      COMMAND "${CMAKE_COMMAND}" -E compare_files "animation/cli_${_frame}.svg"
        "animation/py_${_frame}.svg"
      WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    set_tests_properties("Animation_foot_reveal_same_${_frame}" PROPERTIES
      DEPENDS "Animation_foot_reveal_cli;Animation_foot_reveal_py")
  endforeach ()
endif ()

# Style morphing from Python (the wrapped vtkLineStyle::Morph), on a shared CAD part.
if (ILLUSTRATION_WRAP_PYTHON AND EXISTS "${ILLUSTRATION_DATA_DIR}/meshes/cad_joint.ply")
  add_test(NAME ExampleStyleMorphPython
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Styles/style_morph.py"
      "${ILLUSTRATION_DATA_DIR}/meshes/cad_joint.ply" morph
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(ExampleStyleMorphPython PROPERTIES ENVIRONMENT "${_pyenv}"
    PASS_REGULAR_EXPRESSION "morph_1.png")
endif ()

# Every C++ source follows VTK's .clang-format (clang-format 14 from Debian).
find_program(CLANG_FORMAT_EXECUTABLE clang-format)
if (CLANG_FORMAT_EXECUTABLE)
  file(GLOB_RECURSE _illustration_sources
    "${PROJECT_SOURCE_DIR}/Filters/*.h" "${PROJECT_SOURCE_DIR}/Filters/*.cxx"
    "${PROJECT_SOURCE_DIR}/IO/*.h" "${PROJECT_SOURCE_DIR}/IO/*.cxx"
    "${PROJECT_SOURCE_DIR}/Rendering/*.h" "${PROJECT_SOURCE_DIR}/Rendering/*.cxx"
    "${PROJECT_SOURCE_DIR}/Examples/*.h" "${PROJECT_SOURCE_DIR}/Examples/*.cxx"
    "${PROJECT_SOURCE_DIR}/Testing/*.h" "${PROJECT_SOURCE_DIR}/Testing/*.cxx")
  add_test(NAME TestFormatting
    COMMAND "${CLANG_FORMAT_EXECUTABLE}" --dry-run --Werror ${_illustration_sources}
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
endif ()
