# Tests of the ParaView plug-in, run by pvbatch (ParaView's Python from the install root
# of Wrapping/ParaView/make-paraview-root.sh) under Xvfb: ParaView's render views need X.
find_program(XVFB_RUN xvfb-run)
find_program(ILLUSTRATION_PVBATCH pvbatch HINTS "${ParaView_PREFIX_PATH}/bin" NO_DEFAULT_PATH)
find_program(ILLUSTRATION_MPIEXEC NAMES mpiexec mpirun)
set(ILLUSTRATION_REFERENCE_ILLUSTRATE "" CACHE FILEPATH
  "The illustrate command of the VTK configuration: the plug-in's drawings are compared to its own")
if (NOT XVFB_RUN OR NOT ILLUSTRATION_PVBATCH)
  message(STATUS "Illustration: no xvfb-run or pvbatch; the plug-in's tests are not added")
  return ()
endif ()
set(_pv_env "PYTHONPATH=${ParaView_PREFIX_PATH}/${PARAVIEW_PYTHONPATH}")

add_test(NAME TestParaViewPlugin
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/xvfb_retry.sh" "${XVFB_RUN}" "${ILLUSTRATION_PVBATCH}"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestParaViewPlugin.py" "$<TARGET_FILE:Illustration>"
    "${PROJECT_SOURCE_DIR}/Examples/Data/foot_bones_26.ply" "${CMAKE_CURRENT_BINARY_DIR}/plugin"
    ${ILLUSTRATION_REFERENCE_ILLUSTRATE})
# One X server at a time: two `xvfb-run -a` started together may pick one display.
set_tests_properties(TestParaViewPlugin PROPERTIES ENVIRONMENT "${_pv_env}" TIMEOUT 300
  RESOURCE_LOCK xvfb)

# The pvpython figure example draws what illustrate draws from the same effect file.
add_test(NAME ExampleParaViewFigure
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/xvfb_retry.sh" "${XVFB_RUN}" "${ILLUSTRATION_PVBATCH}"
    "${PROJECT_SOURCE_DIR}/Examples/ParaView/paper_figure_sphere.py" "$<TARGET_FILE:Illustration>"
    "${PROJECT_SOURCE_DIR}/Examples/Data/foot_bones_26.ply" "${CMAKE_CURRENT_BINARY_DIR}/figure"
    $<$<BOOL:${ILLUSTRATION_REFERENCE_ILLUSTRATE}>:--check-with> ${ILLUSTRATION_REFERENCE_ILLUSTRATE})
set_tests_properties(ExampleParaViewFigure PROPERTIES ENVIRONMENT "${_pv_env}" TIMEOUT 300
  RESOURCE_LOCK xvfb)

# Serial against two MPI ranks (RedistributeDataSet splits the scene): the same drawing.
if (ILLUSTRATION_MPIEXEC)
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  add_test(NAME TestParaViewDistributed
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestParaViewDistributed.py"
      "${ILLUSTRATION_PVBATCH}" "${ILLUSTRATION_MPIEXEC}" "$<TARGET_FILE:Illustration>"
      "${PROJECT_SOURCE_DIR}/Examples/ParaView/pvbatch_drawing.py"
      "${CMAKE_CURRENT_BINARY_DIR}/distributed"
      "${PROJECT_SOURCE_DIR}/Examples/Data/foot_bones_26.ply" "${ILLUSTRATION_DATA_DIR}")
  set_tests_properties(TestParaViewDistributed PROPERTIES ENVIRONMENT "${_pv_env}" TIMEOUT 600
    PROCESSORS 2)
else ()
  message(STATUS "Illustration: no mpiexec; TestParaViewDistributed is not added")
endif ()

# A pvbatch script ended by sys.exit() after a drawing exits cleanly (no abort at exit).
add_test(NAME TestExitAfterDrawing
  COMMAND "${ILLUSTRATION_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestExitAfterDrawing.py"
    "$<TARGET_FILE:Illustration>" "${PROJECT_SOURCE_DIR}/Examples/Data/foot_bones_26.ply")
set_tests_properties(TestExitAfterDrawing PROPERTIES ENVIRONMENT "${_pv_env}" TIMEOUT 120)
