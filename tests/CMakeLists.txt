find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per folder of src/, each test file mirroring a source file.
function(fracdem_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE fracdem_internal GTest::gtest GTest::gtest_main fracdem_warnings)
  target_compile_definitions(${name} PRIVATE FRACDEM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()
# Its tests for ctest; those matching `threaded` (a gtest filter) start `processors` threads, and
# say so, so that ctest -j does not run them beside others on the cores they take.
function(fracdem_discover name)
  cmake_parse_arguments(arg "" "THREADED;PROCESSORS" "" ${ARGN})
  if(arg_THREADED)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${arg_THREADED}" PROPERTIES TIMEOUT 600)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${arg_THREADED}"
                         PROPERTIES TIMEOUT 600 PROCESSORS ${arg_PROCESSORS})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endfunction()

fracdem_test(test_fractional
  fractional/test_mittag_leffler.cpp
  fractional/test_gauss_rule.cpp
  fractional/test_soe_kernel.cpp
  fractional/test_caputo.cpp
  fractional/test_caputo_convergence.cpp
  fractional/test_caputo_fast.cpp
)
fracdem_discover(test_fractional)

fracdem_test(test_simulation
  simulation/test_impact.cpp
  simulation/test_history_tolerance.cpp
  simulation/test_classical_laws.cpp
  simulation/test_events.cpp
  simulation/test_external.cpp
  simulation/test_threads.cpp
  simulation/test_layout.cpp
  simulation/test_population.cpp
  simulation/test_edit.cpp
  simulation/test_step.cpp
  simulation/test_friction.cpp
  simulation/test_vector_overlap.cpp
  simulation/test_wall_shapes.cpp
  simulation/test_wall_motion.cpp
  simulation/test_lees_edwards.cpp
  simulation/test_hertz_mindlin.cpp
  simulation/test_mesh_walls.cpp
)
fracdem_discover(test_simulation THREADED "Threads.*:Layout.*" PROCESSORS 4)

fracdem_test(test_eventdriven
  eventdriven/test_collision.cpp
  eventdriven/test_hard_spheres.cpp
)
fracdem_discover(test_eventdriven)

# the processes' collective operations: alone, and under mpirun on 1 to 4 processes (label mpi;
# as root and on fewer cores than processes, with the launcher's leave to)
add_executable(test_comm comm/test_comm.cpp)
target_link_libraries(test_comm PRIVATE fracdem_internal GTest::gtest fracdem_warnings)
add_test(NAME comm.alone COMMAND test_comm)
if(FRACDEM_HAVE_MPI AND MPIEXEC_EXECUTABLE)
  set(FRACDEM_MPI_ENV OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
                      OMPI_MCA_btl_vader_single_copy_mechanism=none)
  foreach(np 1 2 3 4)
    add_test(NAME mpi.comm_${np} COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} $<TARGET_FILE:test_comm>)
    set_tests_properties(mpi.comm_${np} PROPERTIES ENVIRONMENT "${FRACDEM_MPI_ENV}" PROCESSORS ${np} LABELS mpi
                                                      TIMEOUT 120)
  endforeach()
endif()

# heap allocations are counted by replacing operator new: its own executable
fracdem_test(test_alloc simulation/test_alloc.cpp)
fracdem_discover(test_alloc THREADED "Alloc.*" PROCESSORS 2)

fracdem_test(test_engine
  contact/test_table.cpp
  core/test_arrays.cpp
  core/test_exact_sum.cpp
  model/test_compile.cpp
  model/test_checks.cpp
  neighbor/test_pairs.cpp
  neighbor/test_shear_box.cpp
)
fracdem_discover(test_engine THREADED "Pairs.ListMatchesBruteForce" PROCESSORS 3)

# the files' side: the primitives, the scenario reader, checkpoints, the run driver (and the
# fractional law's calibration, which runs binary contacts through them)
fracdem_test(test_io
  io/test_buffered_writer.cpp
  io/test_json.cpp
  scenario/test_scenario.cpp
  scenario/test_stl.cpp
  checkpoint/test_checkpoint.cpp
  checkpoint/test_checkpoint_sizes.cpp
  domain/test_migrate.cpp
  domain/test_bricks.cpp
  domain/test_balance.cpp
  run/test_run.cpp
  fractional/test_calibrate.cpp
)
fracdem_discover(test_io)

# The command line, end to end (tests/cli/test_cli.py); Debian's python3 with a VTK module (python3-vtk9's
# or ParaView's).
foreach(case version broken golden resume interrupt checkpoint_errors vtk walls kill progress calibrate unstable pour
             friction paper_fig2 paper_fig3 paper_fig4 paper_fig4_event_driven np_study)
  add_test(NAME cli.${case}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.py ${case}
                   --fracdem $<TARGET_FILE:fracdem_cli> --root ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.${case} PROPERTIES TIMEOUT 600)
endforeach()

# Data safety: resume, signals, a directory in use, a full disk (tests/cli/test_robust.py).
foreach(case resume_every resume_branch resume_backwards sigterm left_domain lock stale_frames full_disk arguments
             big_scenario)
  add_test(NAME robust.${case}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_robust.py ${case}
                   --fracdem $<TARGET_FILE:fracdem_cli> --root ${PROJECT_SOURCE_DIR})
  set_tests_properties(robust.${case} PROPERTIES TIMEOUT 600)
endforeach()
# A run split between processes: the same bytes on 1 to 4 (tests/cli/test_split.py).
if(FRACDEM_HAVE_MPI AND MPIEXEC_EXECUTABLE)
  foreach(case same_bytes resume failures old_history rebalance)
    add_test(NAME mpi.split_${case}
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_split.py ${case}
                     --fracdem $<TARGET_FILE:fracdem_cli> --root ${PROJECT_SOURCE_DIR})
    set_tests_properties(mpi.split_${case} PROPERTIES ENVIRONMENT "${FRACDEM_MPI_ENV};FRACDEM_MPIEXEC=${MPIEXEC_EXECUTABLE}"
                                                          PROCESSORS 4 LABELS mpi TIMEOUT 900)
  endforeach()
endif()

# Memory order never shows in the outputs (tests/cli/test_order.py).
add_test(NAME order.memory_order
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_order.py memory_order
                 --fracdem $<TARGET_FILE:fracdem_cli> --root ${PROJECT_SOURCE_DIR})
set_tests_properties(order.memory_order PROPERTIES TIMEOUT 600)

# Checkpoints at sizes and in situations the small runs do not reach (tests/cli/test_checkpoints.py).
foreach(case big_resume not_a_file second_signal output_sizes)
  add_test(NAME checkpoint.${case}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_checkpoints.py ${case}
                   --fracdem $<TARGET_FILE:fracdem_cli> --root ${PROJECT_SOURCE_DIR})
  set_tests_properties(checkpoint.${case} PROPERTIES TIMEOUT 600)
endforeach()

# Hostile and edge-case input (tests/cli/test_inputs.py; the corpus tests/scenarios/hostile/).
foreach(case hostile csv_columns inserts summary calibrate_range empty_output)
  add_test(NAME inputs.${case}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_inputs.py ${case}
                   --fracdem $<TARGET_FILE:fracdem_cli> --root ${PROJECT_SOURCE_DIR})
  set_tests_properties(inputs.${case} PROPERTIES TIMEOUT 600)
endforeach()

# The commands of README.md and the docs, run as written on a copy of the tracked files.
add_test(NAME docs.readme COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_docs.py readme
                                  --fracdem $<TARGET_FILE:fracdem_cli> --root ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.readme PROPERTIES TIMEOUT 600)

# Fuzz targets (tests/fuzz/README.md): the stored corpus replays through each target in make test;
# make fuzz builds them with clang and libFuzzer (FRACDEM_FUZZ) and grows the corpus.
foreach(target scenario particles_csv checkpoint)
  add_executable(replay-${target} fuzz/fuzz_${target}.cpp fuzz/replay.cpp)
  target_link_libraries(replay-${target} PRIVATE fracdem_internal fracdem_warnings)
  add_test(NAME fuzz.replay_${target} COMMAND replay-${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target})
  set_tests_properties(fuzz.replay_${target} PROPERTIES TIMEOUT 600)
  if(FRACDEM_FUZZ)
    add_executable(fuzz-${target} fuzz/fuzz_${target}.cpp)
    target_link_libraries(fuzz-${target} PRIVATE fracdem_internal fracdem_warnings)
    target_link_options(fuzz-${target} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()

# The public API stands alone: every header of include/fracdem/ compiles by itself with include/ as
# the only project path, the example program built on it runs, and src/'s folders keep their layers.
file(GLOB public_headers RELATIVE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/include/fracdem/*.hpp)
set(header_units)
foreach(h ${public_headers})
  string(MAKE_C_IDENTIFIER ${h} unit)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/headers/${unit}.cpp "#include \"${h}\"\n")
  list(APPEND header_units ${CMAKE_CURRENT_BINARY_DIR}/headers/${unit}.cpp)
endforeach()
add_library(public_headers_alone OBJECT ${header_units})
target_include_directories(public_headers_alone PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(public_headers_alone PRIVATE fracdem_warnings)
# Beside LAMMPS on a frictional problem (tests/cli/test_lammps.py) and a confined compression
# (tests/cli/test_lammps_compression.py), where LAMMPS is installed
# (Debian's lammps package; CI installs it).
find_program(FRACDEM_LMP lmp)
if(FRACDEM_LMP)
  add_test(NAME crosscheck.lammps_friction
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_lammps.py --fracdem $<TARGET_FILE:fracdem_cli>
                   --lmp ${FRACDEM_LMP})
  set_tests_properties(crosscheck.lammps_friction PROPERTIES TIMEOUT 600)
  # a confined compression's stress-strain curve beside LAMMPS's, within the seeds' spread
  add_test(NAME crosscheck.lammps_compression
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_lammps_compression.py
                   --fracdem $<TARGET_FILE:fracdem_cli> --lmp ${FRACDEM_LMP})
  set_tests_properties(crosscheck.lammps_compression PROPERTIES TIMEOUT 900)
endif()

# a flat-bottomed silo's discharge through three outlets against Beverloo's correlation (the
# published C and k), within 10% (examples/walls/beverloo.py: three runs of a few minutes at once)
add_test(NAME example.beverloo
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/examples/walls/beverloo.py $<TARGET_FILE:fracdem_cli>
                 ${CMAKE_CURRENT_BINARY_DIR}/beverloo --check 0.10)
set_tests_properties(example.beverloo PROPERTIES TIMEOUT 2400 PROCESSORS 2)
add_test(NAME example.api COMMAND api-example)
add_test(NAME architecture.layers COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/architecture/test_layers.py
                                          ${PROJECT_SOURCE_DIR})
add_test(NAME architecture.shape COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/architecture/test_shape.py
                                         ${PROJECT_SOURCE_DIR})
add_test(NAME architecture.references COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/architecture/test_references.py
                                              ${PROJECT_SOURCE_DIR})
# the Python module's suite (pytest), against the CLI of this build. Under the sanitizers Python
# (not instrumented) loads their runtime first, leaks unchecked (the interpreter's own allocations
# live to its end), and resident memory is the sanitizer's own, so its test is left out there.
if(FRACDEM_HAVE_PYTHON)
  set(FRACDEM_PY_ENV "PYTHONPATH=${CMAKE_BINARY_DIR}/python;FRACDEM_BIN=$<TARGET_FILE:fracdem_cli>;FRACDEM_ROOT=${PROJECT_SOURCE_DIR};FRACDEM_PYTHONPATH=${CMAKE_BINARY_DIR}/python")
  set(FRACDEM_PY_SELECT)
  if(FRACDEM_SANITIZE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE asan_lib
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE ubsan_lib
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND FRACDEM_PY_ENV "LD_PRELOAD=${asan_lib} ${ubsan_lib}" "ASAN_OPTIONS=abort_on_error=1:detect_leaks=0")
    set(FRACDEM_PY_SELECT -k "not memory_stays_flat")
  endif()
  foreach(suite api views run)
    add_test(NAME python.${suite}
             COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${FRACDEM_PY_SELECT}
                     ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${suite}.py)
    set_tests_properties(python.${suite} PROPERTIES TIMEOUT 900 ENVIRONMENT "${FRACDEM_PY_ENV}")
  endforeach()
  # the Python examples run (each draws its figure into the build tree)
  foreach(example fig2 pour_heap force_network)
    if(FRACDEM_SANITIZE)
      break()
    endif()
    add_test(NAME example.python_${example}
             COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/examples/python/${example}.py
                     -o ${CMAKE_CURRENT_BINARY_DIR}/python_examples/${example}.png
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(example.python_${example} PROPERTIES TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
  endforeach()
endif()
# fracdem installed into a fresh prefix and used from outside the tree (CMake package, pkg-config)
if(NOT FRACDEM_SANITIZE AND NOT FRACDEM_FUZZ)
  add_test(NAME install.package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh ${CMAKE_BINARY_DIR}
                                        ${PROJECT_SOURCE_DIR} ${FRACDEM_HAVE_PYTHON})
  set_tests_properties(install.package PROPERTIES TIMEOUT 600)
endif()
