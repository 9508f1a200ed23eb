# The Python module `exitflow` (python/exitflow.cpp, docs/python.md): pybind11 over the engine library.
# Built into build/python/, so that `PYTHONPATH=build/python python3 -c "import exitflow"` works from the
# build tree; `cmake --install` puts it in PREFIX/lib/python3.X/site-packages (EXITFLOW_PYTHON_DIR).
# Needs Python's headers (python3-dev) and pybind11 (pybind11-dev); without them the rest builds.
#
# The interpreter: Debian's /usr/bin/python3 where it exists, as for the tests of the workflow's scripts
# (tests/python/CMakeLists.txt): it has numpy (python3-numpy), which a python3 found earlier on the PATH
# (a pyenv shim, a venv) may lack. -DPython3_EXECUTABLE=... picks another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)  # after Python3: pybind11 then builds for that interpreter
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  if(NOT pybind11_FOUND)
    set(pybind11_FOUND FALSE)
  endif()
  message(STATUS "exitflow: the Python module is not built: it needs Python 3's headers and pybind11 "
                 "(Debian: apt-get install python3-dev pybind11-dev; Python3 found: ${Python3_FOUND}, "
                 "pybind11 found: ${pybind11_FOUND})")
  return()
endif()
message(STATUS "exitflow: the Python module for ${Python3_EXECUTABLE} (${Python3_VERSION}), "
               "pybind11 ${pybind11_VERSION}: build/python (docs/python.md)")

pybind11_add_module(exitflow_python exitflow.cpp)
target_link_libraries(exitflow_python PRIVATE exitflow_core)
# A shared module can link the static engine library only if its code is position-independent.
set_target_properties(exitflow_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The module is `exitflow` (python3 -c "import exitflow"); the target has another name, as the program
# `exitflow` has that one.
set_target_properties(exitflow_python PROPERTIES OUTPUT_NAME exitflow
                                                 LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)

set(EXITFLOW_PYTHON_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages
    CACHE STRING "where cmake --install puts the Python module, relative to the prefix")
install(TARGETS exitflow_python LIBRARY DESTINATION ${EXITFLOW_PYTHON_DIR})
# For the tests (tests/pymodule) and the install test: the interpreter and the folder of the module.
set(EXITFLOW_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)
