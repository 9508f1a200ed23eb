# Tests of the Python module (python/exitflow.cpp, docs/python.md), with pytest (Debian python3-pytest),
# against the CLI of the same build: one CTest test per file. Not registered when the module is not
# built (python/CMakeLists.txt says why) or its interpreter lacks pytest or numpy.
if(NOT EXITFLOW_PYTHON_EXECUTABLE)
  return()
endif()
execute_process(COMMAND ${EXITFLOW_PYTHON_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE no_pytest
                OUTPUT_QUIET ERROR_QUIET)
if(no_pytest)
  message(STATUS "exitflow: the Python module's tests are not registered: ${EXITFLOW_PYTHON_EXECUTABLE} lacks "
                 "pytest or numpy (Debian: apt-get install python3-pytest python3-numpy)")
  return()
endif()
foreach(name run world errors threads leaks docs)
  add_test(NAME pymodule_${name}
           COMMAND ${EXITFLOW_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider test_${name}.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(pymodule_${name} PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;EXITFLOW=$<TARGET_FILE:exitflow>;EXITFLOW_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endforeach()
