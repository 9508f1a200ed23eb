add_executable(unit_tests test_geometry.cpp test_dynamics.cpp test_scene.cpp test_integrators.cpp test_stability.cpp test_pinned.cpp test_distance_forces.cpp test_output.cpp test_checkpoint.cpp test_clog.cpp test_simd.cpp test_sort.cpp test_fields.cpp test_obstacles.cpp)
target_link_libraries(unit_tests PRIVATE exitflow_core GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(unit_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# The pinned trajectories with glibc's sin, cos and atan2 built without FMA, as an x86-64 without FMA
# and AVX2 would run them (test_pinned.cpp): GLIBC_TUNABLES hides the two from glibc's choice, and
# EXITFLOW_EXPECT_LIBM makes the test fail if the choice did not change.
add_test(NAME pinned_trajectory_without_fma COMMAND unit_tests --gtest_filter=PinnedTrajectory.*
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(pinned_trajectory_without_fma PROPERTIES
                     ENVIRONMENT "GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA,-FMA4;EXITFLOW_EXPECT_LIBM=no_fma")

# Installing the engine and using it from another project.
add_subdirectory(install)

# Tests of the workflow's Python scripts (clogging statistics).
add_subdirectory(python)

# Tests of the Python module `exitflow` (python/), when it is built.
add_subdirectory(pymodule)

# The ParaView frames read back with VTK's own reader and compared with the CSV frames of the same run
# (tests/vtk_readback.py). Debian's python3-vtk9 belongs to the system Python, hence /usr/bin/python3;
# without the vtk module the test is skipped (exit 77), never passed.
set(EXITFLOW_VTK_PYTHON /usr/bin/python3 CACHE FILEPATH "a Python with the vtk module (Debian python3-vtk9)")
add_test(NAME vtk_readback
         COMMAND ${EXITFLOW_VTK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/vtk_readback.py $<TARGET_FILE:exitflow>
                 ${CMAKE_CURRENT_BINARY_DIR}/vtk_readback
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(vtk_readback PROPERTIES SKIP_RETURN_CODE 77)

# A real run stopped by SIGTERM and SIGINT and resumed (tests/cli/checkpoint_signal.sh).
add_test(NAME checkpoint_signal COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/checkpoint_signal.sh $<TARGET_FILE:exitflow>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# Snakemake and the run it is executing killed with SIGKILL, then rerun (tests/cli/pipeline_kill.sh).
find_program(SNAKEMAKE snakemake)
if(SNAKEMAKE)
  add_test(NAME pipeline_kill COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/pipeline_kill.sh ${CMAKE_BINARY_DIR}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(pipeline_kill PROPERTIES RUN_SERIAL TRUE)  # times a run; not beside the others
endif()
