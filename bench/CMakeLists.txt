# The performance suite (issue 6): `bash bench/run.sh` builds and runs it. Not a test: it is never run by ctest.
add_executable(exitflow-bench bench.cpp)
target_link_libraries(exitflow-bench PRIVATE exitflow_core)
target_compile_definitions(exitflow-bench PRIVATE
  EXITFLOW_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  EXITFLOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(exitflow-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# two-cores: the gain two threads can have on this machine apart from exitflow (bench/two_cores.cpp).
add_executable(two-cores two_cores.cpp)
target_link_libraries(two-cores PRIVATE OpenMP::OpenMP_CXX)
set_target_properties(two-cores PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
