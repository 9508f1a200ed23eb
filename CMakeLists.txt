cmake_minimum_required(VERSION 3.18)
project(exitflow VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Results must not depend on the compiler's choice of fused multiply-adds (determinism test).
add_compile_options(-Wall -Wextra -ffp-contract=off)

option(EXITFLOW_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(EXITFLOW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(OpenMP REQUIRED)  # contact.threads > 1: the parallel contact pass (sim/src/contacts_threads.cpp)
find_package(hwy REQUIRED)     # contact.simd: vector kernels dispatched at run time (sim/src/contacts_simd.cpp)

# Version string for provenance: git describe of the source tree, written at every build into
# build/generated/exitflow_version.hpp (cmake/version.cmake; read by sim/src/run.cpp, version()).
set(EXITFLOW_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/exitflow_version.hpp)
add_custom_target(exitflow_version
                  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${EXITFLOW_VERSION_HEADER}
                          -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake
                  BYPRODUCTS ${EXITFLOW_VERSION_HEADER}
                  COMMENT "git describe into ${EXITFLOW_VERSION_HEADER}")

include(GNUInstallDirs)  # install destinations: bin/, lib/, include/ (README.md, "Using the engine from another project")
add_subdirectory(sim)

# The Python module `exitflow` (python/, docs/python.md): built when pybind11 and Python's headers are
# found (python/CMakeLists.txt says so either way). Not under the sanitizers: a module built with
# AddressSanitizer cannot be loaded by a Python built without it.
option(EXITFLOW_PYTHON "Build the Python module (needs pybind11-dev, python3-dev)" ON)
if(EXITFLOW_PYTHON AND EXITFLOW_SANITIZE)
  message(STATUS "exitflow: the Python module is not built with EXITFLOW_SANITIZE")
elseif(EXITFLOW_PYTHON)
  add_subdirectory(python)
endif()

enable_testing()
find_package(GTest REQUIRED)
add_subdirectory(tests)

# Optional parts, each in its own folder: the fit tool, the Box2D cross-check, the numerics study,
# the benchmarks, the movie renderer (render/) and the scene-parser fuzzer (fuzz/; its target needs clang). -DEXITFLOW_PARTS="analysis" builds a subset.
set(EXITFLOW_PARTS "analysis;crosscheck;study;bench;render;fuzz" CACHE STRING "optional parts to build")
foreach(part ${EXITFLOW_PARTS})
  if(EXISTS ${CMAKE_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

# The CMake package of the engine: `cmake --install BUILD --prefix P` puts the programs in P/bin, the
# library and its headers in P/lib and P/include/exitflow (install rules beside each target), and this
# package in P/lib/cmake/exitflow, so that another project's find_package(exitflow) gives exitflow::core.
# tests/install checks all of it.
include(CMakePackageConfigHelpers)
set(EXITFLOW_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/exitflow)
install(EXPORT exitflowTargets NAMESPACE exitflow:: FILE exitflowTargets.cmake DESTINATION ${EXITFLOW_CMAKE_DIR})
configure_package_config_file(cmake/exitflowConfig.cmake.in ${CMAKE_BINARY_DIR}/cmake/exitflowConfig.cmake
                              INSTALL_DESTINATION ${EXITFLOW_CMAKE_DIR})
# Before 1.0 a minor version may change the interface: find_package(exitflow 0.1) accepts 0.1.x only.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/exitflowConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cmake/exitflowConfig.cmake ${CMAKE_BINARY_DIR}/cmake/exitflowConfigVersion.cmake
        DESTINATION ${EXITFLOW_CMAKE_DIR})
