# shard_numerics: particles and neighbours, kernels, Riemann solver, interaction sums,
# boundaries, time integration, scene building and the simulation driver.
add_library(shard_numerics OBJECT
  particles/particle_store.cpp
  particles/lattice.cpp
  particles/neighbour_list.cpp
  boundaries/images.cpp
  interaction/pair_inputs.cpp
  interaction/gradient_pass.cpp
  interaction/pair_pass.cpp
  interaction/contact_gap.cpp
  interaction/nonlocal_average.cpp
  integration/time_step.cpp
  integration/advance_state.cpp
  simulation/scene_builder.cpp
  simulation/stage.cpp
  simulation/neighbour_schedule.cpp
  simulation/simulation.cpp
  simulation/reach.cpp
  parallel/communicator.cpp
  parallel/decomposition.cpp
  parallel/migration.cpp
  parallel/halo.cpp
  parallel/gather.cpp
  parallel/id_blocks.cpp
  parallel/contact_gap_ranks.cpp
  parallel/domain.cpp
)
# MPI: the parallel/ layer (a one-rank run never calls it, and needs no mpirun).
target_link_libraries(shard_numerics PUBLIC shard_common shard_materials shard_scene OpenMP::OpenMP_CXX MPI::MPI_CXX)
target_compile_options(shard_numerics PRIVATE ${SHARD_WARNINGS})
