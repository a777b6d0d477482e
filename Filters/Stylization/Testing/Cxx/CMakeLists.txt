vtk_add_test_cxx(vtkIllustrationStylizationCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestIllustrativeEffects.cxx
  TestLineStyles.cxx
  TestPieces.cxx
  TestStylizationMisuse.cxx)
vtk_test_cxx_executable(vtkIllustrationStylizationCxxTests tests DISABLE_FLOATING_POINT_EXCEPTIONS)
include("${PROJECT_SOURCE_DIR}/Testing/Cxx/IllustrationTesting.cmake")
illustration_test_driver(vtkIllustrationStylizationCxxTests)

# The line stages and effects distributed over two MPI processes against one process
# (Debian's VTK 9.1 has VTK::ParallelMPI; mpiexec is Open MPI's, package openmpi-bin).
if (TARGET VTK::ParallelMPI)
  find_package(MPI COMPONENTS C)
endif ()
if (TARGET VTK::ParallelMPI AND MPIEXEC_EXECUTABLE)
  add_executable(TestDistributedLines TestDistributedLines.cxx)
  target_link_libraries(TestDistributedLines PRIVATE Illustration::Lines Illustration::Stylization
    VTK::ParallelMPI VTK::IOPLY VTK::FiltersSources)
  illustration_test_driver(TestDistributedLines)
  add_test(NAME TestDistributedLines
    COMMAND "${MPIEXEC_EXECUTABLE}" ${MPIEXEC_NUMPROC_FLAG} 2 "$<TARGET_FILE:TestDistributedLines>"
      "${PROJECT_SOURCE_DIR}/Examples/Data/foot_bones_26.ply")
  # Open MPI: two processes on any machine, also as root (CI containers). In the
  # sanitizer build, full stacks (Open MPI's plug-ins have no frame pointers), so that
  # lsan.supp recognises the allocations Open MPI keeps until exit.
  set_tests_properties(TestDistributedLines PROPERTIES TIMEOUT 300 PROCESSORS 2
    ENVIRONMENT "OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1:fast_unwind_on_malloc=0;LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/Testing/Fuzz/lsan.supp:fast_unwind_on_malloc=0")
else ()
  message(STATUS "Illustration: no VTK::ParallelMPI or mpiexec; TestDistributedLines is not added")
endif ()
