# Decomposed runs (solver/shard/parallel/): the same scenes on 1 … 4 ranks, bitwise against
# the serial run. mpirun runs as root in CI: Open MPI then needs its explicit permission.
# --oversubscribe: 4 ranks on the 2 cores.
find_program(SHARD_MPIEXEC NAMES mpirun mpiexec REQUIRED)
set(SHARD_MPI_ENV OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1)

# shard_mpi_test(NAME LIBS...): tests/parallel/NAME.cpp with the MPI GoogleTest main, run
# on 1 … 4 ranks as parallel_<NAME without "test_">_np<N>.
function(shard_mpi_test name)
  add_executable(${name} ${name}.cpp mpi_gtest_main.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} shardlib GTest::gtest MPI::MPI_CXX)
  target_compile_options(${name} PRIVATE ${SHARD_WARNINGS})
  target_compile_definitions(${name} PRIVATE SHARD_TEST_MATERIALS_DIR="${PROJECT_SOURCE_DIR}/cases/materials")
  string(REGEX REPLACE "^test_" "" short ${name})
  foreach(np 1 2 3 4)
    add_test(NAME parallel_${short}_np${np}
             COMMAND ${SHARD_MPIEXEC} --oversubscribe -np ${np} $<TARGET_FILE:${name}>)
    set_tests_properties(parallel_${short}_np${np} PROPERTIES
      ENVIRONMENT "${SHARD_MPI_ENV}" LABELS parallel PROCESSORS 2 TIMEOUT 300)
  endforeach()
endfunction()

shard_mpi_test(test_rank_independence)

# Checkpoints written collectively with parallel HDF5: the serial file, and restarts from it.
shard_mpi_test(test_collective_checkpoint shard_output)

# The command line under mpirun (check_mpi_cli.sh says what each mode asserts).
foreach(mode matches_serial bad_input one_rank_fails sigterm)
  add_test(NAME parallel_cli_${mode}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_mpi_cli.sh ${mode} $<TARGET_FILE:shard>
                   ${PROJECT_SOURCE_DIR}/cases ${CMAKE_CURRENT_BINARY_DIR}/cli_${mode})
  set_tests_properties(parallel_cli_${mode} PROPERTIES LABELS parallel PROCESSORS 2 TIMEOUT 600)
endforeach()
