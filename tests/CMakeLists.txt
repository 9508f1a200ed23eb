add_executable(unit_tests test_geometry.cpp test_dynamics.cpp test_scene.cpp test_integrators.cpp test_stability.cpp test_pinned.cpp test_distance_forces.cpp test_output.cpp)
target_link_libraries(unit_tests PRIVATE exitflow_core GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(unit_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# Installing the engine and using it from another project.
add_subdirectory(install)

# Tests of the workflow's Python scripts (clogging statistics).
add_subdirectory(python)
