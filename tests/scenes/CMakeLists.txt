# Scene regression tests: the paper's scenes from cases/, coarsened with --set (style.md
# "small case files the tests reuse"). Outputs go to the build tree.
#
# BC4 plate impact (issue 4), coarsened: Δ = 20 µm (the case's 10 µm halved), a 40 µm strip
# (2 rows; the case's 50 µm is 2.5 cells at 20 µm), a record of 1.5 µs and a 4 mm LiF window
# (the window's rear cannot signal back to the interface before 0.734 + 4/7.16 + 4/9.67 =
# 1.71 µs, so the shorter window changes nothing in the record). Same flyer, target, materials
# and walls. 1916 particles, 2451 steps: 22-28 s of CPU on one core (37-145 s wall on the
# shared, loaded 2-core machine). The checker compares the precursor with impedance_match.py.
find_program(SHARD_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SHARD_SYSTEM_PYTHON)
  find_program(SHARD_SYSTEM_PYTHON python3)
endif()
find_program(SHARD_PVPYTHON pvpython)
find_program(SHARD_XVFB_RUN xvfb-run)

set(SHARD_BC4_COARSE ${CMAKE_CURRENT_BINARY_DIR}/bc4_coarse)
add_test(NAME scenes.bc4_coarse.run
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_scene.sh $<TARGET_FILE:shard> ${SHARD_BC4_COARSE}
                 ${PROJECT_SOURCE_DIR}/cases/bc4.toml
                 --set "scene.spacing=20 um" --set "scene.end_time=1.5 us"
                 --set "body.flyer.y=[\"0 um\",\"40 um\"]" --set "body.target.y=[\"0 um\",\"40 um\"]"
                 --set "body.window.y=[\"0 um\",\"40 um\"]" --set "wall[1].point=[\"0 um\",\"40 um\"]"
                 --set "body.window.x=[\"10.32 mm\",\"14.32 mm\"]" --set "output.interval=0.5 us")
set_tests_properties(scenes.bc4_coarse.run PROPERTIES FIXTURES_SETUP scenes_bc4_coarse TIMEOUT 300)

if(SHARD_SYSTEM_PYTHON)
  # Precursor at A against the impedance match computed by postprocess/impedance_match.py
  # from the library constants (0.738 km/s, σ_HEL of B4C transmitted into LiF): amplitude
  # within 5 % and arrival within 2 % of 10.32 mm / c_L, the issue's tolerances. The
  # amplitude passes since the deviator is driven by the corrected velocity gradient
  # (numerics.deviator_rate, README "Method choices"); with method.md's contact L it is 8 %
  # low (the strip leaves uniaxial strain, tests/numerics/test_uniaxial_strain.cpp).
  add_test(NAME scenes.bc4_coarse.precursor
           COMMAND ${SHARD_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_plate_precursor.py ${SHARD_BC4_COARSE}
                   --postprocess ${PROJECT_SOURCE_DIR}/postprocess --case bc4
                   --amplitude-tol 0.05 --arrival-tol 0.02)
  set_tests_properties(scenes.bc4_coarse.precursor PROPERTIES FIXTURES_REQUIRED scenes_bc4_coarse TIMEOUT 60)
  # Energy to round-off in the same run: its walls (free slip, holding tension) are at rest
  # and do no work (check_energy_roundoff.py; 3.3e-10, 20x over, before pair_vector.hpp).
  add_test(NAME scenes.bc4_coarse.energy
           COMMAND ${SHARD_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_energy_roundoff.py ${SHARD_BC4_COARSE})
  set_tests_properties(scenes.bc4_coarse.energy PROPERTIES FIXTURES_REQUIRED scenes_bc4_coarse TIMEOUT 60)
  add_test(NAME scenes.impedance_match_table
           COMMAND ${SHARD_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_impedance_match.py
                   ${PROJECT_SOURCE_DIR}/postprocess)
  set_tests_properties(scenes.impedance_match_table PROPERTIES TIMEOUT 60)
endif()

if(SHARD_PVPYTHON AND SHARD_XVFB_RUN)
  set(png ${CMAKE_CURRENT_BINARY_DIR}/bc4_coarse_plate_velocity.png)
  add_test(NAME scenes.bc4_coarse.plot_pvpython
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_png.sh ${png}
                   ${SHARD_XVFB_RUN} -a ${SHARD_PVPYTHON} ${PROJECT_SOURCE_DIR}/postprocess/plate_velocity.py
                   ${SHARD_BC4_COARSE} --out ${png})
  set_tests_properties(scenes.bc4_coarse.plot_pvpython PROPERTIES FIXTURES_REQUIRED scenes_bc4_coarse TIMEOUT 120)
endif()
