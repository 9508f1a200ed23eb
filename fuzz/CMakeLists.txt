# The scene-parser fuzzer (issue 13, item 3). fuzz/README.md says how to run it.
#
# Every build: the harness and a test that replays fuzz/regressions/ (every input the fuzzer ever
# found) and fuzz/corpus/ through it, so a g++ build keeps the findings fixed.
add_library(exitflow_scene_harness STATIC scene_harness.cpp)
target_include_directories(exitflow_scene_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(exitflow_scene_harness PUBLIC exitflow_core)

include(GoogleTest)
add_executable(fuzz_inputs_test test_fuzz_inputs.cpp)
target_compile_definitions(fuzz_inputs_test PRIVATE EXITFLOW_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(fuzz_inputs_test PRIVATE exitflow_scene_harness GTest::gtest_main)
gtest_discover_tests(fuzz_inputs_test)

# Clang only: the libFuzzer target (g++ has no libFuzzer). For coverage guidance inside the scene reader
# the engine library must be instrumented too; that needs the sanitizer runtimes in every program, so
# it is done only in a sanitized build (-DEXITFLOW_SANITIZE=ON, as fuzz/run.sh configures build-fuzz).
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_executable(scene_fuzzer fuzz_scene.cpp)
  target_compile_options(scene_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(scene_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(scene_fuzzer PRIVATE exitflow_scene_harness)
  if(EXITFLOW_SANITIZE)
    target_compile_options(exitflow_core PRIVATE -fsanitize=fuzzer-no-link)
    target_compile_options(exitflow_scene_harness PRIVATE -fsanitize=fuzzer-no-link)
  else()
    message(STATUS "fuzz: scene_fuzzer without coverage of the engine library; configure with -DEXITFLOW_SANITIZE=ON (fuzz/run.sh does)")
  endif()
endif()
