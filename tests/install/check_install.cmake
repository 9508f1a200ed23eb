# The test install_consumer (tests/install/CMakeLists.txt): installs the build tree into a fresh prefix,
# checks what is there, runs the installed `exitflow --version`, then configures, builds and runs
# consumer/, a project that finds the engine with find_package(exitflow) and links exitflow::core.
# Run as cmake -DBUILD_DIR=.. -DSOURCE_DIR=.. -DWORK_DIR=.. -DCXX=.. -DBUILD_TYPE=.. -DGENERATOR=..
#   -DBUILT=<build/exitflow> -DHAVE_FIT=0|1 -DHAVE_BOX2D=0|1 [-DPYTHON=<python3> -DPYTHON_DIR=<lib/python3.X/site-packages>]
#   -P check_install.cmake          (PYTHON empty: the Python module was not built)
cmake_minimum_required(VERSION 3.18)

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install_consumer: ${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(step_out "${out}" PARENT_SCOPE)
endfunction()

set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

# 1. Install.
run_step("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

# 2. What is there: the programs and nothing else in bin/, every public header, the library, the package.
set(expected exitflow)
if(HAVE_BOX2D)
  list(APPEND expected exitflow-box2d)
endif()
if(HAVE_FIT)
  list(APPEND expected exitflow-fit)
endif()
list(SORT expected)
file(GLOB programs RELATIVE ${prefix}/bin ${prefix}/bin/*)
list(SORT programs)
if(NOT programs STREQUAL expected)
  message(FATAL_ERROR "install_consumer: bin/ holds '${programs}', expected '${expected}'")
endif()
file(GLOB_RECURSE headers RELATIVE ${SOURCE_DIR}/sim/include ${SOURCE_DIR}/sim/include/exitflow/*.hpp)
foreach(h ${headers})
  if(NOT EXISTS ${prefix}/include/${h})
    message(FATAL_ERROR "install_consumer: header include/${h} is not installed")
  endif()
endforeach()
file(GLOB_RECURSE libs ${prefix}/lib*/libexitflow_core.*)
file(GLOB_RECURSE configs ${prefix}/lib*/cmake/exitflow/exitflowConfig.cmake)
if(NOT libs OR NOT configs)
  message(FATAL_ERROR "install_consumer: lib/libexitflow_core.* ('${libs}') or "
                      "lib/cmake/exitflow/exitflowConfig.cmake ('${configs}') is not installed")
endif()

# 3. The installed program runs and is this build: the same version as the built build/exitflow.
run_step("build/exitflow --version" ${BUILT} --version)
string(STRIP "${step_out}" VERSION)
run_step("bin/exitflow --version" ${prefix}/bin/exitflow --version)
string(STRIP "${step_out}" printed)
if(NOT printed STREQUAL VERSION OR VERSION STREQUAL "")
  message(FATAL_ERROR "install_consumer: bin/exitflow --version printed '${printed}', expected '${VERSION}'")
endif()

# 3b. The Python module, where it was built: imported from the prefix alone, and this build's.
if(PYTHON)
  run_step("import exitflow from the prefix" ${CMAKE_COMMAND} -E env PYTHONPATH=${prefix}/${PYTHON_DIR}
           ${PYTHON} -c "import exitflow as e\nprint(e.__version__, e.__file__)")  # (no ';': CMake's list separator)
  string(STRIP "${step_out}" printed)
  if(NOT printed MATCHES "^${VERSION} ${prefix}/${PYTHON_DIR}/exitflow[.]")
    message(FATAL_ERROR "install_consumer: the installed module printed '${printed}', expected '${VERSION} "
                        "${prefix}/${PYTHON_DIR}/exitflow.*'")
  endif()
endif()

# 4. A project outside the tree: find_package(exitflow) from the prefix only, build, run.
run_step("configure the consumer" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/install/consumer -B ${WORK_DIR}/consumer
         -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_PREFIX_PATH=${prefix}
         -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
run_step("build the consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
run_step("run the consumer" ${WORK_DIR}/consumer/consumer)
message(STATUS "consumer: ${step_out}")
# The scene of main.cpp: 40 particles, 100 steps, a time and a dt above zero.
if(NOT step_out MATCHES "^bodies 40 steps 100 time ([0-9.e+-]+) dt ([0-9.e+-]+)\n$")
  message(FATAL_ERROR "install_consumer: unexpected consumer output '${step_out}' (expected 'bodies 40 steps 100 ...')")
endif()
set(time ${CMAKE_MATCH_1})
set(dt ${CMAKE_MATCH_2})
if(NOT time GREATER 0 OR NOT dt GREATER 0)
  message(FATAL_ERROR "install_consumer: the consumer's world did not advance: '${step_out}'")
endif()
message(STATUS "install_consumer: ok (prefix ${prefix})")
