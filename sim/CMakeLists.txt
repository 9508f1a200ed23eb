# The engine library, one file per stage of the time step (see include/exitflow/world.hpp).
add_library(exitflow_core
  src/geometry.cpp      # narrow phase: skeleton distances
  src/bodies.cpp        # shapes, masses, moments of inertia
  src/trig.cpp          # sin, cos and atan2 of the step, the same bits on every x86-64
  src/neighbours.cpp    # 1. neighbour search (cell grid + Verlet list with contact history)
  src/contact_laws.cpp  # the contact laws of contact.law (laws/*.hpp, contact_laws.hpp)
  src/contacts.cpp      # 2. contacts: the narrow phase, law and path of the scene
  src/contacts_scalar.cpp   # 2. contacts: the scalar path
  src/contacts_vector.cpp   # 2. contacts: the vector path of disks and stadia
  src/contacts_polygons.cpp # 2. contacts: the path of polygons
  src/contacts_threads.cpp  # 2. contacts: the threaded step
  src/contacts_simd.cpp # 2. contacts: their vector kernels for disks and stadia (Highway, chosen at run time)
  src/distance_forces.cpp # 3. forces at a distance (social repulsion, ...)
  src/driving.cpp       # 4. driving forces, pedestrian torque
  src/integrate.cpp     # 5. integrators
  src/measure.cpp       # 6. exits, flow rate, energies
  src/fields.cpp        # 6. coarse-grained fields (measure.fields)
  src/bunker.cpp        # scene geometry, filling, re-injection
  src/obstacles.cpp     # fixed obstacles: their walls and placement checks
  src/world.cpp         # the time step
  src/scene.cpp         # scene files
  src/run.cpp           # the run loop (both engines)
  src/output.cpp        # the writers of a run's files
  src/checkpoint.cpp    # checkpoints: save, check, resume; the stop flag of signals
)
target_include_directories(exitflow_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# sim/ itself: Highway's foreach_target.h includes src/contacts_simd.cpp once per instruction set.
target_include_directories(exitflow_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(exitflow_core PRIVATE ${CMAKE_BINARY_DIR}/generated)  # exitflow_version.hpp
add_dependencies(exitflow_core exitflow_version)
target_link_libraries(exitflow_core PUBLIC yaml-cpp fmt::fmt nlohmann_json::nlohmann_json PRIVATE OpenSSL::Crypto OpenMP::OpenMP_CXX hwy::hwy)

add_executable(exitflow app/main.cpp)
target_link_libraries(exitflow PRIVATE exitflow_core CLI11::CLI11)
# The binary sits at build/exitflow, where the workflow expects it.
set_target_properties(exitflow PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Installation (README.md, "Using the engine from another project"). The library is exitflow::core,
# here (the alias) and for find_package(exitflow) (the export set, written by the top-level CMakeLists.txt).
add_library(exitflow::core ALIAS exitflow_core)
set_target_properties(exitflow_core PROPERTIES EXPORT_NAME core)
target_compile_features(exitflow_core PUBLIC cxx_std_17)  # the headers need C++17 in the users too
if(EXITFLOW_SANITIZE)
  # A sanitized library needs the sanitizer runtimes in every program that links it.
  target_link_options(exitflow_core INTERFACE -fsanitize=address,undefined)
endif()
install(TARGETS exitflow_core EXPORT exitflowTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/exitflow DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(TARGETS exitflow RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
