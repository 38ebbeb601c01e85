# The fracdem library: everything but the CLI. Sources are listed by folder (ARCHITECTURE.md).
add_library(fracdem STATIC
  fractional/mittag_leffler.cpp
  fractional/soe_kernel.cpp
  fractional/caputo.cpp
  fractional/caputo_direct.cpp
  fractional/caputo_fast.cpp
  core/nearest.cpp
  model/interaction.cpp
  model/compile.cpp
  model/calibrate.cpp
  neighbor/pairs.cpp
  contact/contact_table.cpp
  integrate/verlet.cpp
  integrate/rk4.cpp
  simulation/forces.cpp
  simulation/step_context.cpp
  simulation/step.cpp
  simulation/diagnostics.cpp
  io/scenario.cpp
  io/scenario_generate.cpp
  io/generate.cpp
  io/particles_csv.cpp
  io/files.cpp
  io/vtk.cpp
  io/output.cpp
  io/checkpoint.cpp
  io/run.cpp
)
target_include_directories(fracdem
  PUBLIC ${PROJECT_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/generated
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
# internal headers are used by tests and benchmarks through this target too
target_include_directories(fracdem PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
find_package(yaml-cpp REQUIRED)
find_package(OpenMP REQUIRED)
target_link_libraries(fracdem PUBLIC fmt::fmt OpenMP::OpenMP_CXX PRIVATE yaml-cpp fracdem_warnings)
