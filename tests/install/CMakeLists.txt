# install_consumer: `cmake --install` of this build tree into a fresh prefix under this folder, the
# installed `exitflow --version`, and a project outside the tree (consumer/) built against that prefix
# with find_package(exitflow) + exitflow::core. Reuses the built tree: one file to compile.
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND}
                 -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
                 -DCXX=${CMAKE_CXX_COMPILER} -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -DGENERATOR=${CMAKE_GENERATOR}
                 -DBUILT=$<TARGET_FILE:exitflow>
                 -DHAVE_FIT=$<TARGET_EXISTS:exitflow-fit> -DHAVE_BOX2D=$<TARGET_EXISTS:exitflow-box2d>
                 -DPYTHON=${EXITFLOW_PYTHON_EXECUTABLE} -DPYTHON_DIR=${EXITFLOW_PYTHON_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
set_tests_properties(install_consumer PROPERTIES TIMEOUT 300)
