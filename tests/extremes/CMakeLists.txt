# Extremes (issue 6): coarse, fast runs at the edges of the method's range — impact speed,
# Courant number, thin bodies, fine spacing, fully failed material, the axis, a long run —
# each checked against invariants by check_extreme.py. run_sweep.py is the full sweep (by
# hand, not in CI). Every test here is labelled "extremes".
set_property(DIRECTORY PROPERTY LABELS extremes)

# The CFL harness: shard run with the Courant number past the parser's (0, 0.9] bound.
add_executable(shard_cfl_beyond cfl_beyond.cpp)
target_link_libraries(shard_cfl_beyond PRIVATE shard_output shardlib OpenMP::OpenMP_CXX)
target_compile_options(shard_cfl_beyond PRIVATE ${SHARD_WARNINGS})

# The reach check (reach.hpp): unit and Simulation-level tests.
add_executable(test_reach test_reach.cpp)
target_include_directories(test_reach PRIVATE ${PROJECT_SOURCE_DIR}/tests/numerics)
target_link_libraries(test_reach PRIVATE shardlib GTest::gtest_main)
target_compile_options(test_reach PRIVATE ${SHARD_WARNINGS})
gtest_discover_tests(test_reach DISCOVERY_TIMEOUT 60 PROPERTIES LABELS extremes)

if(NOT SHARD_SYSTEM_PYTHON)
  return()
endif()
set(X ${CMAKE_CURRENT_SOURCE_DIR})
set(XC ${X}/cases)
set(XB ${CMAKE_CURRENT_BINARY_DIR})

# shard_extreme(NAME CASE [check_extreme.py options...]): run CASE with `shard run --threads 1`
# into the build tree and check the run directory (check_extreme.py; bounds in invariants.py).
function(shard_extreme name case_file)
  add_test(NAME extremes.${name}
           COMMAND ${SHARD_SYSTEM_PYTHON} ${X}/check_extreme.py $<TARGET_FILE:shard> ${case_file}
                   ${XB}/${name} ${ARGN})
  set_tests_properties(extremes.${name} PROPERTIES TIMEOUT 300)
endfunction()

# Impact speed, B4C on B4C and glass on glass, Δ = 0.1 mm (300 particles, 80-180 steps each).
# Invariants: finite, ρ > 0, D ∈ [0, 1], energy to round-off (planar, no walls), and no
# interpenetration (d_ij ≥ ½ (w_i + w_j)/2, invariants.py). At 10 m/s no particle gets much
# faster than the flyer: the bound is what the same elastic impact gives as one body (the
# flyer's particles of a single body given 10 m/s, so no contact at all, same spacing):
# 10.72 m/s (B4C constants, planar), 10.38 and 11.03 m/s (glass, axisymmetric, Δ = 0.1 and
# 0.05 mm), where the reflections from the free rear face and sides superpose at the far
# corners; +1.5 %. Two bodies with the frictionless contact reach 10.97 (b4c_10), 11.09
# (cfl.b4c_0.05), 10.68 (glass_10) and 10.30 m/s (axis_impact_10). (The earlier bound,
# 10.1 m/s, held only because the pair-frame sliding rule transmitted a few per cent too
# little, interaction/frictionless_contact.hpp.) Glass stays intact: even a full velocity reversal loads it to ρ0 c_L v = 0.147 GPa < T = 0.15 GPa.
# (B4C gets no damage bound: ρ0 c_L v = 0.35 GPa > T = 0.26 GPa; the 10 us sweep damages it.)
shard_extreme(impact.b4c_10 ${XC}/impact_b4c.toml --set "body.flyer.velocity=[\"10 m/s\",\"0 m/s\"]"
              --max-speed 11.2)
shard_extreme(impact.glass_10 ${XC}/impact_glass.toml --set "body.flyer.velocity=[\"10 m/s\",\"0 m/s\"]"
              --max-damage 0 --max-speed 11.2)
shard_extreme(impact.b4c_1000 ${XC}/impact_b4c.toml --set "body.flyer.velocity=[\"1 km/s\",\"0 m/s\"]")
# Interpenetration is asserted as "no particle lies inside the convex hull of the other
# bodies' particles within 1.5 Δ of it" (invariants.py). With the acoustic Riemann contact
# alone, glass bodies interpenetrate from 4 km/s: the first particles close by about
# (relative speed / c) Δ before the contact stops them. numerics.contact_gap (default 0.5,
# interaction/contact_gap.hpp) makes pairs of different bodies closer than half their
# cells' touching distance collide inelastically; the control run without it must fail the
# measure (--expect-interpenetration), so the check is shown to detect what it guards.
# The closest approach is reported, not asserted.
shard_extreme(impact.glass_1000 ${XC}/impact_glass.toml --set "body.flyer.velocity=[\"1 km/s\",\"0 m/s\"]")
shard_extreme(impact.glass_4000 ${XC}/impact_glass.toml --set "body.flyer.velocity=[\"4 km/s\",\"0 m/s\"]")
shard_extreme(impact.b4c_8000 ${XC}/impact_b4c.toml --set "body.flyer.velocity=[\"8 km/s\",\"0 m/s\"]")
set(v8 "body.flyer.velocity=[\"8 km/s\",\"0 m/s\"]")
shard_extreme(impact.glass_8000 ${XC}/impact_glass.toml --set ${v8})
shard_extreme(impact.glass_8000.no_contact_gap ${XC}/impact_glass.toml --set ${v8}
              --set "numerics.contact_gap=0" --expect-interpenetration)

# Courant number. CFL 0.05 (B4C, 10 m/s, 1 us, ~1900 steps) passes the bounds above.
# Far above the measured limit (broken from 1.0: run_sweep.py, validation.md "The CFL limit"):
# CFL 20 through the shard_cfl_beyond harness (the parser caps numerics.cfl at 0.9). The
# energy-exact step conserves the total while the instability moves energy from internal to
# kinetic, so a NaN or a negative density came only by chance (CFL 20 at step 217 in one build,
# bounded for the whole run in the next, with particles at 74x the impact speed); the health
# check's energy test catches it at the first step at CFL 3-50 and at step 147 at CFL 1. The
# failure must end in exit 3 with the diagnosis, status "failed", a checkpoint, and a run
# directory whose PVD and frames parse and whose frames (the last good state included) are
# finite with ρ > 0 and D ∈ [0, 1].
shard_extreme(cfl.b4c_0.05 ${XC}/impact_b4c.toml --set "body.flyer.velocity=[\"10 m/s\",\"0 m/s\"]"
              --set "numerics.cfl=0.05" --set "scene.end_time=1 us" --max-speed 11.2)
shard_extreme(cfl.b4c_20_fails ${XC}/impact_b4c.toml --cfl-harness $<TARGET_FILE:shard_cfl_beyond> --cfl 20
              --set "body.flyer.velocity=[\"10 m/s\",\"0 m/s\"]" --set "scene.end_time=10 us"
              --set "output.interval=1 us" --expect-failure)
# Beyond the limit energy moves from internal to kinetic while the total is conserved, so no
# NaN need appear: the health check's energy test (the particles' internal energy, which a
# stress-free start keeps >= 0, below -1 % of their kinetic energy) stops it within two steps
# at twice the limit, for glass as for B4C; and at the parser's largest CFL, 0.9, the same
# impact runs its 10 us with no particle faster than the impact (validation.md "The CFL limit").
shard_extreme(cfl.glass_2_fails ${XC}/impact_glass.toml --cfl-harness $<TARGET_FILE:shard_cfl_beyond> --cfl 2
              --set "body.flyer.velocity=[\"10 m/s\",\"0 m/s\"]" --set "scene.end_time=10 us"
              --set "output.interval=1 us" --expect-failure)
shard_extreme(cfl.b4c_0.9 ${XC}/impact_b4c.toml --set "body.flyer.velocity=[\"10 m/s\",\"0 m/s\"]"
              --set "numerics.cfl=0.9" --set "scene.end_time=10 us" --max-speed 11.2)

# Bodies three particles thick (B4C plates at 1 km/s) and very fine spacing (Δ = 2 µm glass).
shard_extreme(thin_b4c ${XC}/thin_b4c.toml)
shard_extreme(fine_glass ${XC}/fine_glass.toml)

# Fully failed material (glass with T = 0: D = 1 from the first step). Failed material holds
# no tension: P ≥ −T (1 − D) = 0 exactly, and no principal stress above 1 % of the intact
# stress scale of the load — compression ρ0 c_L v/2 = 7.4 GPa at 1 km/s, tension
# ρ0 c_L v = 2.9 GPa at 200 m/s. The 1 %: the explicit JH-2 update caps S on the surface of
# the lagged Pⁿ (method.md §7 steps 6-11), so where P falls within a step
# σ1 = −Pⁿ⁺¹ + (2/3) σ_f(Pⁿ) can be briefly positive (measured 37 MPa = 0.5 % in compression,
# 24 Pa in tension).
shard_extreme(failed_compression ${XC}/failed_compression.toml --failed-material --max-tension 7.4e7)
shard_extreme(failed_tension ${XC}/failed_tension.toml --failed-material --max-tension 2.9e7 --max-speed 200.5)

# The axis (axisymmetric). No round-off energy bound there (the hoop terms are per-particle
# sources, invariants.py), so the energy is checked by refinement: the error must at least
# halve when Δ halves (measured, max over the record: converging rod 11.7 % -> 3.2 %, elastic
# rod impact 4.5 % -> 1.4 %), and the coarse run must stay under its measured error
# rounded up (15 %, 5 %) — a regression bound, not a physical one. The rod impact at 1 km/s does
# not converge (0.13 / 0.24 / 0.37 % at Δ = 0.1 / 0.05 / 0.025 mm, README "Reliability"): it gets a
# regression bound of 1 % at Δ = 0.05 mm and the gap is reported (0.30 Δ measured).
shard_extreme(axis_converging ${XC}/axis_converging.toml --set "scene.spacing=0.1 mm"
              --refine-energy --energy-tol 0.15)
shard_extreme(axis_impact_10 ${XC}/axis_impact.toml --set "scene.spacing=0.1 mm"
              --set "body.flyer.velocity=[\"10 m/s\",\"0 m/s\"]" --refine-energy --energy-tol 0.05
              --max-damage 0 --max-speed 11.2)
shard_extreme(axis_impact_1000 ${XC}/axis_impact.toml --energy-tol 0.01)

# A long run: > 1e5 steps on 16 particles (~5 s); energy to round-off over all of them.
shard_extreme(long_run ${XC}/long_run.toml --min-steps 100000)

# The reach check through the CLI: a wall overtakes a particle -> exit 3, field "wall[0] distance".
shard_extreme(reach_wall_exit_3 ${XC}/reach_wall.toml --expect-failure --expect-field "wall[0] distance")
