# The engine library, one file per stage of the time step (see include/exitflow/world.hpp).
add_library(exitflow_core
  src/geometry.cpp      # narrow phase: skeleton distances
  src/bodies.cpp        # shapes, masses, moments of inertia
  src/neighbours.cpp    # 1. neighbour search (cell grid + Verlet list with contact history)
  src/contact_law.cpp   #    closed forms of the contact law
  src/contacts.cpp      # 2. contacts: narrow phase + contact law over the list
  src/driving.cpp       # 3. driving forces, pedestrian torque
  src/integrate.cpp     # 4. integrators
  src/measure.cpp       # 5. exits, flow rate, energies
  src/bunker.cpp        # scene geometry, filling, re-injection
  src/world.cpp         # the time step
  src/scene.cpp         # scene files
  src/run.cpp           # run loop and outputs
)
target_include_directories(exitflow_core PUBLIC include)
target_compile_definitions(exitflow_core PRIVATE EXITFLOW_VERSION="${EXITFLOW_GIT}")
target_link_libraries(exitflow_core PUBLIC yaml-cpp fmt::fmt nlohmann_json::nlohmann_json PRIVATE OpenSSL::Crypto OpenMP::OpenMP_CXX)

add_executable(exitflow app/main.cpp)
target_link_libraries(exitflow PRIVATE exitflow_core CLI11::CLI11)
# The binary sits at build/exitflow, where the workflow expects it.
set_target_properties(exitflow PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
