# The fracdem library: everything but the CLI. Sources are listed by folder, each
# folder depending only on the ones before it (the order: docs/architecture.md, "The public API and
# the layers").
add_library(fracdem STATIC
  fractional/mittag_leffler.cpp
  fractional/gauss_rule.cpp
  fractional/soe_kernel.cpp
  fractional/caputo.cpp
  fractional/caputo_direct.cpp
  fractional/caputo_fast.cpp
  fractional/uniform_weights.cpp
  fractional/calibrate.cpp
  laws/law.cpp
  core/nearest.cpp
  core/exact_sum.cpp
  comm/comm.cpp
  model/interaction.cpp
  walls/wall.cpp
  walls/mesh.cpp
  model/build.cpp
  model/check_law.cpp
  model/check_step.cpp
  model/check_placement.cpp
  model/check_wall.cpp
  model/check_shear.cpp
  model/check_split.cpp
  model/check_material.cpp
  neighbor/grid.cpp
  neighbor/list.cpp
  neighbor/order.cpp
  external/forces.cpp
  contact/table.cpp
  contact/rebuild.cpp
  contact/merge.cpp
  contact/gather.cpp
  contact/checks.cpp
  contact/commit.cpp
  integrate/verlet.cpp
  integrate/rk4.cpp
  eventdriven/step.cpp
  simulation/compile.cpp
  simulation/state.cpp
  simulation/step.cpp
  simulation/population.cpp
  simulation/edit.cpp
  simulation/diagnostics.cpp
  simulation/walls.cpp
  simulation/shear.cpp
  simulation/consistency.cpp
  io/files.cpp
  io/json.cpp
  io/buffered_writer.cpp
  scenario/document.cpp
  scenario/scenario.cpp
  scenario/parse_walls.cpp
  scenario/stl.cpp
  scenario/parse_generate.cpp
  scenario/generate.cpp
  scenario/particles_csv.cpp
  output/vtk.cpp
  output/forces.cpp
  output/walls.cpp
  output/output.cpp
  checkpoint/contact_codec.cpp
  checkpoint/checkpoint.cpp
  domain/migrate.cpp
  domain/balance.cpp
  domain/bricks.cpp
  domain/split.cpp
  run/summary.cpp
  run/recorder.cpp
  run/driver.cpp
  run/split_run.cpp
  run/run.cpp
)
add_library(fracdem::fracdem ALIAS fracdem)
# the public API is include/fracdem/ alone; its users need C++20 (vec.hpp's defaulted comparisons)
target_include_directories(fracdem PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                          $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>
                                          $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                   PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_features(fracdem PUBLIC cxx_std_20)
set_target_properties(fracdem PROPERTIES POSITION_INDEPENDENT_CODE ON)  # (a Python module links it)
find_package(yaml-cpp REQUIRED)
find_package(OpenMP REQUIRED)
target_link_libraries(fracdem PUBLIC fmt::fmt OpenMP::OpenMP_CXX PRIVATE yaml-cpp $<BUILD_INTERFACE:fracdem_warnings>)
# MPI where it is found (FRACDEM_MPI=OFF leaves it out): runs on several processes under mpirun
if(FRACDEM_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(MPI_CXX_FOUND)
  target_link_libraries(fracdem PUBLIC MPI::MPI_CXX)
  target_compile_definitions(fracdem PRIVATE FRACDEM_HAVE_MPI=1)
  message(STATUS "fracdem: MPI ${MPI_CXX_VERSION} (runs on several processes under mpirun)")
else()
  message(STATUS "fracdem: without MPI (runs on one process; install libopenmpi-dev for more)")
endif()
set(FRACDEM_HAVE_MPI ${MPI_CXX_FOUND} PARENT_SCOPE)

# the internal headers too, for the CLI, the tests and the benchmarks
add_library(fracdem_internal INTERFACE)
target_include_directories(fracdem_internal INTERFACE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fracdem_internal INTERFACE fracdem)
