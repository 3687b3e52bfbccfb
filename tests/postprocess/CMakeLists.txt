# Post-processing tests (issue 5): failure_front.py and render_damage.py under
# `xvfb-run -a pvpython`, on a synthetic run with a known front and on coarse glass-rod runs
# made with the `shard` binary; and the half model (glass_rod_pair_half.toml) against the
# pair (glass_rod_pair.toml). Each run happens once (FIXTURES); outputs stay in the build tree.
# The checks that need no ParaView run with Debian's /usr/bin/python3 (numpy + ParaView's vtk).
find_program(SHARD_PVPYTHON pvpython)
find_program(SHARD_XVFB_RUN xvfb-run)
find_program(SHARD_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)

# Speed–accuracy study (issue 7): the Pareto front, the --advice pick and the figure of
# postprocess/speed_accuracy.py on a synthetic study CSV with a known answer. Needs only
# Debian's python3 (numpy, matplotlib), so it sits before the ParaView check below.
if(SHARD_DEBIAN_PYTHON)
  add_test(NAME postprocess.speed_accuracy_pareto
           COMMAND ${SHARD_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_speed_accuracy.py
                   ${PROJECT_SOURCE_DIR}/postprocess ${CMAKE_CURRENT_BINARY_DIR}/speed_accuracy)
  set_tests_properties(postprocess.speed_accuracy_pareto PROPERTIES TIMEOUT 120)
endif()

if(NOT (SHARD_PVPYTHON AND SHARD_XVFB_RUN AND SHARD_DEBIAN_PYTHON))
  message(STATUS "tests/postprocess: pvpython, xvfb-run or /usr/bin/python3 missing; skipped")
  return()
endif()

set(PP ${PROJECT_SOURCE_DIR}/postprocess)
set(HERE ${CMAKE_CURRENT_SOURCE_DIR})
set(OUT ${CMAKE_CURRENT_BINARY_DIR})
set(PV ${SHARD_XVFB_RUN} -a ${SHARD_PVPYTHON})
set(PY ${SHARD_DEBIAN_PYTHON})

# pp_test(NAME SETUP fixture-or-"" REQUIRES fixtures... COMMAND ...)
function(pp_test name)
  cmake_parse_arguments(T "" "SETUP;TIMEOUT" "REQUIRES;COMMAND" ${ARGN})
  add_test(NAME postprocess.${name} COMMAND ${T_COMMAND})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  set_tests_properties(postprocess.${name} PROPERTIES TIMEOUT ${T_TIMEOUT})
  if(T_SETUP)
    set_tests_properties(postprocess.${name} PROPERTIES FIXTURES_SETUP ${T_SETUP})
  endif()
  if(T_REQUIRES)
    set_tests_properties(postprocess.${name} PROPERTIES FIXTURES_REQUIRED "${T_REQUIRES}")
  endif()
endfunction()

# The front-convergence study script end to end at 1 mm (two ~1 s runs), with the rate limit's
# exact consequence D(t) <= rate t.
pp_test(front_convergence_script COMMAND ${PY} ${HERE}/check_front_convergence.py ${PP}
        $<TARGET_FILE:shard> ${OUT}/front_convergence)
# run_speed_accuracy.py's quick glass_regularised grid: the regularised material, the error
# definition against the reference row, and rows of other scenes kept
pp_test(speed_accuracy_runs COMMAND ${PY} ${HERE}/check_speed_accuracy_runs.py ${PP}
        $<TARGET_FILE:shard> ${OUT}/speed_accuracy_runs)

# (a) the front definition on a synthetic series with a known answer (no simulation).
set(SYN ${OUT}/synthetic_run)
pp_test(synthetic_write SETUP pp_synth COMMAND ${PY} ${HERE}/write_synthetic_run.py ${SYN})
pp_test(synthetic_front SETUP pp_synth_front REQUIRES pp_synth
        COMMAND ${PV} ${PP}/failure_front.py ${SYN} --out ${SYN}/front.csv --plot ${SYN}/front.png)
pp_test(synthetic_front_values REQUIRES pp_synth_front
        COMMAND ${PY} ${HERE}/check_front_csv.py ${SYN}/front.csv ${SYN}/expected.csv)
# (the options and the error path under Debian's python3, which the script also supports)
pp_test(synthetic_front_options SETUP pp_synth_front2 REQUIRES pp_synth
        COMMAND ${PY} ${PP}/failure_front.py ${SYN} --threshold 0.98 --origin-velocity 100
                --out ${SYN}/front_t098_v100.csv)
pp_test(synthetic_front_options_values REQUIRES pp_synth_front2
        COMMAND ${PY} ${HERE}/check_front_csv.py ${SYN}/front_t098_v100.csv ${SYN}/expected_t098_v100.csv)
pp_test(synthetic_render SETUP pp_synth_png REQUIRES pp_synth
        COMMAND ${PV} ${PP}/render_damage.py ${SYN} --time 3us --out ${SYN}/D_3us.png)
# the witness body has no damage model: drawn in the neutral grey, not as intact
pp_test(synthetic_render_colours REQUIRES pp_synth_png
        COMMAND ${PY} ${HERE}/check_png_colours.py ${PP} ${SYN}/D_3us.png --min-pixels 2000 --symmetric
                --neutral-pixels 20000)
pp_test(synthetic_front_headline REQUIRES pp_synth
        COMMAND ${PY} ${HERE}/check_front_headline.py ${PP} ${SYN})
pp_test(synthetic_front_missing_body
        COMMAND ${PY} ${PP}/failure_front.py ${SYN} --body nobody --out ${SYN}/none.csv REQUIRES pp_synth)
set_tests_properties(postprocess.synthetic_front_missing_body PROPERTIES
  PASS_REGULAR_EXPRESSION "failure_front: .*no body named 'nobody' \\(bodies: impactor, target, witness\\)")
# Several runs side by side: the synthetic run twice. At 2 µs its failed_length is the face
# (0.2 mm) + 3 whole columns + 12/12.5 + 4.5/12.5 of a 1 mm column = 4.52 mm
# (write_synthetic_run.py), and a run compared with itself differs by 0; the figure is written.
pp_test(synthetic_front_convergence_plot REQUIRES pp_synth
        COMMAND ${PY} ${PP}/plot_front_convergence.py ${SYN} ${SYN} --labels a,b --time 2us
                --out ${SYN}/convergence.png)
set_tests_properties(postprocess.synthetic_front_convergence_plot PROPERTIES
  PASS_REGULAR_EXPRESSION "b: t = 2 µs  front_connected 4.70 mm  front_section 3.70 mm  failed_length 4.52 mm  \\(from the previous run: failed_length 0.00 mm, front_connected 0.00 mm\\)\nwrote .*convergence.png")
pp_test(synthetic_front_convergence_labels REQUIRES pp_synth
        COMMAND ${PY} ${PP}/plot_front_convergence.py ${SYN} --labels a,b --out ${SYN}/none.png)
set_tests_properties(postprocess.synthetic_front_convergence_labels PROPERTIES
  PASS_REGULAR_EXPRESSION "plot_front_convergence: --labels: 2 labels for 1 runs")

# (b) coarse glass-rod runs (Δ = 0.5 mm, 5 µs; a few seconds each on one thread).
# --force: a re-run of the suite replaces the previous run (shard run refuses otherwise)
set(COARSE --set "scene.spacing=0.5 mm" --set "scene.end_time=5 us" --threads 1 --quiet --force)
set(PAIR ${OUT}/rod_pair)
set(PAIR_COM ${OUT}/rod_pair_com)
set(HALF ${OUT}/rod_pair_half)
pp_test(rod_pair_run SETUP pp_pair TIMEOUT 300
        COMMAND $<TARGET_FILE:shard> run ${PROJECT_SOURCE_DIR}/cases/glass_rod_pair.toml --out ${PAIR} ${COARSE})
# the pair in its centre-of-mass frame (±250 m/s): the exact mirror image of the half model
pp_test(rod_pair_com_run SETUP pp_pair_com TIMEOUT 300
        COMMAND $<TARGET_FILE:shard> run ${PROJECT_SOURCE_DIR}/cases/glass_rod_pair.toml --out ${PAIR_COM} ${COARSE}
                --set "body.impactor.velocity=[\"250 m/s\", \"0 m/s\"]"
                --set "body.target.velocity=[\"-250 m/s\", \"0 m/s\"]")
pp_test(rod_half_run SETUP pp_half TIMEOUT 300
        COMMAND $<TARGET_FILE:shard> run ${PROJECT_SOURCE_DIR}/cases/glass_rod_pair_half.toml --out ${HALF} ${COARSE})

pp_test(rod_pair_render SETUP pp_pair_png REQUIRES pp_pair
        COMMAND ${PV} ${PP}/render_damage.py ${PAIR} --time 5us --out ${PAIR}/D_5us.png)
pp_test(rod_pair_render_colours REQUIRES pp_pair_png
        COMMAND ${PY} ${HERE}/check_png_colours.py ${PP} ${PAIR}/D_5us.png --min-pixels 2000 --symmetric)
pp_test(rod_pair_front SETUP pp_pair_front REQUIRES pp_pair
        COMMAND ${PV} ${PP}/failure_front.py ${PAIR} --out ${PAIR}/front.csv --plot ${PAIR}/front.png)
pp_test(rod_pair_front_monotone REQUIRES pp_pair_front
        COMMAND ${PY} ${HERE}/check_front_monotone.py ${PAIR}/front.csv --min-final 0.005)
pp_test(rod_pair_com_front SETUP pp_pair_com_front REQUIRES pp_pair_com
        COMMAND ${PV} ${PP}/failure_front.py ${PAIR_COM} --out ${PAIR_COM}/front.csv)
pp_test(rod_half_front SETUP pp_half_front REQUIRES pp_half
        COMMAND ${PV} ${PP}/failure_front.py ${HALF} --out ${HALF}/front.csv)

# (c) the half model against the pair. In the centre-of-mass frame the two are the same
# discrete problem (mirror symmetry) up to round-off — each particle sums its neighbours in
# key order, and the pair's keys order them differently from the half model's images — so the
# probes agree to 1 % until damage reaches them and the fronts within one spacing over the
# whole record. Failed glass amplifies round-off: at surface_2mm a difference of 4e-5 m/s at
# 1 µs (D = 1 there) grows to 6 m/s by 5 µs (e-folding ≈ 60 ns) with one build's roundings,
# and stays below 1e-5 m/s with another's; the record after damage is printed, not checked.
pp_test(rod_half_matches_pair_com REQUIRES "pp_half_front;pp_pair_com_front"
        COMMAND ${PY} ${HERE}/check_half_matches_pair.py ${PP} ${PAIR_COM} ${HALF}
                ${PAIR_COM}/front.csv ${HALF}/front.csv --frame-velocity 0 --tolerance 0.01 --until-damage)
# Against the lab-frame pair (target at rest; CoM velocity = lab − 250 m/s, position = lab − 250 m/s·t):
# the front within one spacing at every frame; probe velocities within 1 % until damage starts
# at the probe (after it, the explicit JH-2 failure is sensitive to the time-step sequence,
# which differs between the frames through |v| in the CFL condition; see the README).
pp_test(rod_half_matches_pair_lab REQUIRES "pp_half_front;pp_pair_front"
        COMMAND ${PY} ${HERE}/check_half_matches_pair.py ${PP} ${PAIR} ${HALF}
                ${PAIR}/front.csv ${HALF}/front.csv --frame-velocity 250 --tolerance 0.01 --until-damage)

# (d) plate_velocity.py warns about a record too short for what it reports: BC4 coarsened to
# a 1 us record (40 um, 2-row strip; the plastic wave reaches A only at ~2 us).
set(SHORT ${OUT}/bc4_short)
pp_test(bc4_short_run SETUP pp_bc4_short TIMEOUT 300
        COMMAND $<TARGET_FILE:shard> run ${PROJECT_SOURCE_DIR}/cases/bc4.toml --out ${SHORT} --threads 1 --quiet --force
                --set "scene.spacing=40 um" --set "scene.end_time=1 us"
                --set "body.flyer.y=[\"0 um\",\"80 um\"]" --set "body.target.y=[\"0 um\",\"80 um\"]"
                --set "body.window.y=[\"0 um\",\"80 um\"]" --set "wall[1].point=[\"0 um\",\"80 um\"]"
                --set "probe.A.at=[\"10.3 mm\",\"20 um\"]" --set "probe.A_lif.at=[\"10.34 mm\",\"20 um\"]"
                --set "probe.mid.at=[\"5.14 mm\",\"20 um\"]")
pp_test(plate_velocity_short_record REQUIRES pp_bc4_short
        COMMAND ${PY} ${PP}/plate_velocity.py ${SHORT} --out ${SHORT}/plate.png)
set_tests_properties(postprocess.plate_velocity_short_record PROPERTIES
  PASS_REGULAR_EXPRESSION "warning: .*before the plastic wave can reach A")
