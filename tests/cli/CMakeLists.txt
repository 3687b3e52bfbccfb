# tests of the `shard` executable: the input-error contract (exit 2, one stderr line naming
# the key, nothing written) for each class of bad input, and a small end-to-end run.
set_property(DIRECTORY PROPERTY LABELS output cli)
set(SHARD_CLI_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(SHARD_EXPECT_INPUT_ERROR ${CMAKE_CURRENT_SOURCE_DIR}/expect_input_error.sh)

# shard_cli_input_error(NAME KEY [TOUCH file] ARGS ...)
function(shard_cli_input_error name key)
  set(extra)
  if(ARGV2 STREQUAL "TOUCH")
    set(extra --touch ${ARGV3})
    list(SUBLIST ARGN 2 -1 args)
  else()
    set(args ${ARGN})
  endif()
  add_test(NAME cli.input_error.${name}
           COMMAND bash ${SHARD_EXPECT_INPUT_ERROR} $<TARGET_FILE:shard> ${key} ${extra} -- ${args})
endfunction()

set(D ${SHARD_CLI_DATA})
# case-file errors (parser), through `run` and `check`
shard_cli_input_error(unknown_key        "titel"            run ${D}/bad_unknown_key.toml --out out)
shard_cli_input_error(missing_key        "scene.spacing"    run ${D}/bad_missing_key.toml --out out)
shard_cli_input_error(wrong_dimension    "scene.spacing"    run ${D}/bad_wrong_dimension.toml --out out)
shard_cli_input_error(unknown_material   "unobtainium"      run ${D}/bad_unknown_material.toml --out out)
shard_cli_input_error(overlapping_bodies "overlaps"         run ${D}/bad_overlap.toml --out out)
shard_cli_input_error(thin_body          "body.flyer.y"     run ${D}/bad_thin.toml --out out)
shard_cli_input_error(wall_cuts_body     "wall[0]"          run ${D}/bad_wall_cuts.toml --out out)
shard_cli_input_error(unknown_field      "entropy"          run ${D}/bad_unknown_field.toml --out out)
shard_cli_input_error(syntax             "bad_syntax.toml"  run ${D}/bad_syntax.toml --out out)
shard_cli_input_error(missing_case_file  "no_such_case.toml" run ${D}/no_such_case.toml --out out)
shard_cli_input_error(default_directory  "scene.spacing"    run ${D}/bad_wrong_dimension.toml)
shard_cli_input_error(check_bad_case     "unobtainium"      check ${D}/bad_unknown_material.toml)
# command-line errors
shard_cli_input_error(set_unknown_key    "scene.nope"       run ${D}/good.toml --out out --set scene.nope=1)
shard_cli_input_error(set_wrong_dimension "scene.spacing"   run ${D}/good.toml --out out "--set" "scene.spacing=5 GPa")
shard_cli_input_error(set_no_equals      "--set"            run ${D}/good.toml --out out --set scene.spacing)
shard_cli_input_error(check_set_unknown  "body.nobody"      check ${D}/good.toml --set body.nobody.x=1)
shard_cli_input_error(threads_not_int   "--threads"        run ${D}/good.toml --out out --threads abc)
shard_cli_input_error(threads_zero       "--threads"        run ${D}/good.toml --out out --threads 0)
shard_cli_input_error(balance_unknown    "--balance"        run ${D}/good.toml --out out --balance weight)
shard_cli_input_error(out_is_a_file      "--out" TOUCH in_the_way run ${D}/good.toml --out in_the_way)
shard_cli_input_error(out_under_a_file   "--out" TOUCH in_the_way run ${D}/good.toml --out in_the_way/run)
shard_cli_input_error(restart_missing    "--restart"        run ${D}/good.toml --out out --restart missing.h5)
shard_cli_input_error(restart_not_hdf5   "--restart" TOUCH not.h5 run ${D}/good.toml --out out --restart not.h5)
shard_cli_input_error(unknown_option     "--bogus"          run ${D}/good.toml --bogus)
shard_cli_input_error(no_subcommand      "subcommand")
shard_cli_input_error(materials_unknown  "unobtainium"      materials unobtainium)
shard_cli_input_error(point_unknown_material "unobtainium"  point unobtainium --strain 0.01 --out p.csv)
shard_cli_input_error(point_bad_path     "--path"           point b4c --path sideways --strain 0.01 --out p.csv)
shard_cli_input_error(point_bad_strain   "--strain"         point b4c --strain 1.5 --out p.csv)
shard_cli_input_error(point_bad_steps    "--steps"          point b4c --strain 0.01 --steps 0 --out p.csv)
shard_cli_input_error(point_bad_update   "--jh2-update"     point b4c --strain 0.01 --jh2-update newton --out p.csv)
shard_cli_input_error(point_out_missing_dir "--out"         point b4c --strain 0.01 --out no_dir/p.csv)

# what works
add_test(NAME cli.version COMMAND shard --version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "^shard ${PROJECT_VERSION}")
add_test(NAME cli.help COMMAND shard --help)
set_tests_properties(cli.help PROPERTIES PASS_REGULAR_EXPRESSION "run.*check.*materials.*point")
add_test(NAME cli.materials_list COMMAND shard materials)
set_tests_properties(cli.materials_list PROPERTIES PASS_REGULAR_EXPRESSION "b4c.*jh2")
add_test(NAME cli.materials_one COMMAND shard materials b4c)
set_tests_properties(cli.materials_one PROPERTIES PASS_REGULAR_EXPRESSION "HEL")
add_test(NAME cli.check_good COMMAND shard check ${D}/good.toml)
set_tests_properties(cli.check_good PROPERTIES PASS_REGULAR_EXPRESSION "total +100 particles")
add_test(NAME cli.check_set_before_case COMMAND shard check --set numerics.cfl=0.2 ${D}/good.toml "--set" "scene.spacing=10 um")
set_tests_properties(cli.check_set_before_case PROPERTIES PASS_REGULAR_EXPRESSION "total +400 particles.*cfl 0.2")
add_test(NAME cli.point_csv COMMAND shard point b4c --path uniaxial_strain --strain 0.02 --steps 10 --unload)
set_tests_properties(cli.point_csv PROPERTIES
  PASS_REGULAR_EXPRESSION "^step,strain,pressure,sigma_eq,D,dP_bulk,plastic_strain\n0,")

set(SHARD_CLI_RUN ${CMAKE_CURRENT_BINARY_DIR}/good_run)
add_test(NAME cli.run_good COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_run.sh $<TARGET_FILE:shard> ${D}/good.toml ${SHARD_CLI_RUN})
set_tests_properties(cli.run_good PROPERTIES FIXTURES_SETUP shard_cli_run TIMEOUT 300)
if(SHARD_PVPYTHON AND SHARD_XVFB_RUN)
  add_test(NAME cli.run_good_check_frame
           COMMAND ${SHARD_XVFB_RUN} -a ${SHARD_PVPYTHON} ${PROJECT_SOURCE_DIR}/postprocess/check_frame.py
                   ${SHARD_CLI_RUN} --points 100 --strict)
  set_tests_properties(cli.run_good_check_frame PROPERTIES FIXTURES_REQUIRED shard_cli_run TIMEOUT 120)
endif()

add_test(NAME cli.restart_matches_uninterrupted
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_restart.sh $<TARGET_FILE:shard> ${D}/good.toml
                 ${CMAKE_CURRENT_BINARY_DIR}/restart_chain)
set_tests_properties(cli.restart_matches_uninterrupted PROPERTIES TIMEOUT 300)
add_test(NAME cli.restart_matches_uninterrupted_2_threads
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_restart.sh $<TARGET_FILE:shard> ${D}/good.toml
                 ${CMAKE_CURRENT_BINARY_DIR}/restart_chain_2t 2)
set_tests_properties(cli.restart_matches_uninterrupted_2_threads PROPERTIES TIMEOUT 300
                     ENVIRONMENT "OMP_WAIT_POLICY=passive")
# The same chain through the inter-body contact constraint (numerics.contact_gap): glass on
# glass at 8 km/s, whose first columns meet in the first 20 ns, with 2 threads.
add_test(NAME cli.restart_matches_uninterrupted_contact_impulses
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_restart.sh $<TARGET_FILE:shard>
                 ${PROJECT_SOURCE_DIR}/tests/extremes/cases/impact_glass.toml
                 ${CMAKE_CURRENT_BINARY_DIR}/restart_chain_impulses 2 --impulses
                 --set "body.flyer.velocity=[\"8 km/s\",\"0 m/s\"]" --set "output.interval=5 ns")
set_tests_properties(cli.restart_matches_uninterrupted_contact_impulses PROPERTIES TIMEOUT 300
                     ENVIRONMENT "OMP_WAIT_POLICY=passive")

# The same chain with nonlocal JH-2 damage: the averaged driver is state (checkpointed), and
# its cell grid is rebuilt at the neighbour rebuilds, which a restart reproduces.
add_test(NAME cli.restart_matches_uninterrupted_nonlocal_damage
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_restart.sh $<TARGET_FILE:shard> ${D}/nonlocal_b4c.toml
                 ${CMAKE_CURRENT_BINARY_DIR}/restart_chain_nonlocal 2)
set_tests_properties(cli.restart_matches_uninterrupted_nonlocal_damage PROPERTIES TIMEOUT 300
                     ENVIRONMENT "OMP_WAIT_POLICY=passive")

add_test(NAME cli.numerical_failure_exit_3
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_failure.sh $<TARGET_FILE:shard> ${D}/good.toml
                 ${CMAKE_CURRENT_BINARY_DIR}/failure_run)
set_tests_properties(cli.numerical_failure_exit_3 PROPERTIES TIMEOUT 300)

# I/O failure (exit 4): /proc accepts no new files even for root, yet passes the up-front checks.
add_test(NAME cli.io_failure_exit_4
         COMMAND bash -c "\"$0\" run \"$1\" --out /proc/shard_cli_test --quiet; rc=$?; echo rc=$rc; test $rc -eq 4"
                 $<TARGET_FILE:shard> ${D}/good.toml)
set_tests_properties(cli.restart_matches_uninterrupted PROPERTIES FIXTURES_SETUP shard_restart_chain)
# a checkpoint of another scene (here: another spacing, so another particle count) is an input error
shard_cli_input_error(restart_other_scene "--restart" run ${D}/good.toml --out out "--set" "scene.spacing=10 um"
                      --restart ${CMAKE_CURRENT_BINARY_DIR}/restart_chain/restarted/checkpoints/t_000000.010000us.h5)
set_tests_properties(cli.input_error.restart_other_scene PROPERTIES FIXTURES_REQUIRED shard_restart_chain)

# A run killed with SIGKILL mid-run (issue 6): the PVD and its frames parse, the newest
# checkpoint resumes to the end, and the final frame equals the uninterrupted run's.
add_test(NAME cli.killed_run_resumes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_killed_run.sh $<TARGET_FILE:shard> ${D}/good.toml
                 ${CMAKE_CURRENT_BINARY_DIR}/killed_run)
set_tests_properties(cli.killed_run_resumes PROPERTIES TIMEOUT 300)

# Restarts like a production code (docs/running.md): no silent overwrite, --resume.
add_test(NAME cli.no_overwrite_without_force
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_no_overwrite.sh $<TARGET_FILE:shard> ${D}/good.toml
                 ${CMAKE_CURRENT_BINARY_DIR}/no_overwrite)
set_tests_properties(cli.no_overwrite_without_force PROPERTIES TIMEOUT 300)
add_test(NAME cli.resume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_resume.sh $<TARGET_FILE:shard> ${D}/good.toml
                 ${CMAKE_CURRENT_BINARY_DIR}/resume)
set_tests_properties(cli.resume PROPERTIES TIMEOUT 300)
# The units rule (docs/units.md) and the plausibility warnings of check and run.
add_test(NAME cli.units_rule
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_units.sh $<TARGET_FILE:shard> ${D}/good.toml
                 ${CMAKE_CURRENT_BINARY_DIR}/units_rule)
set_tests_properties(cli.units_rule PROPERTIES TIMEOUT 300)
# shard check: frames, checkpoints, steps from the step at t = 0, a measured rate; the disk warning
add_test(NAME cli.check_estimates
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_estimates.sh $<TARGET_FILE:shard> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/check_estimates)
set_tests_properties(cli.check_estimates PROPERTIES TIMEOUT 300)
shard_cli_input_error(keys_unknown_table "TABLE" keys nosuchtable)
shard_cli_input_error(resume_missing_dir "--resume" run --resume no_such_run)

# The key reference in docs/ is the registry's own: a key added to the parser without
# regenerating docs/keys.md (`shard keys --markdown > docs/keys.md`) fails here.
add_test(NAME docs.keys_match_registry
         COMMAND bash -c "\"$0\" keys --markdown | diff -u \"$1\" - && echo 'ok: docs/keys.md lists every key'"
                 $<TARGET_FILE:shard> ${PROJECT_SOURCE_DIR}/docs/keys.md)
set_tests_properties(docs.keys_match_registry PROPERTIES LABELS "cli;docs")

# The installed tree (cmake --install) on its own: examples/ built against find_package(Shard)
# and run, the installed shard's material library, the Python loader (docs/library.md).
add_test(NAME install.example_against_installed_tree
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_install.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/install_tree)
set_tests_properties(install.example_against_installed_tree PROPERTIES TIMEOUT 900 LABELS "cli;install")

# The field registry as the Python run loader reads it (postprocess/shard_fields.json) is the
# solver's own (`shard fields --json`): regenerate the file when a field is added.
add_test(NAME cli.fields_json_matches_loader
         COMMAND bash -c "diff <(\"$0\" fields --json) \"$1\""
                 $<TARGET_FILE:shard> ${PROJECT_SOURCE_DIR}/postprocess/shard_fields.json)
add_test(NAME cli.fields_table COMMAND shard fields)
set_tests_properties(cli.fields_table PROPERTIES PASS_REGULAR_EXPRESSION "plastic_strain.*plastic")

# Johnson-Cook material point: the temperature column follows for JC materials only, and
# --temperature is an input error for a material that carries none.
add_test(NAME cli.point_csv_johnson_cook
         COMMAND shard point copper-ofhc-jc --path pure_shear --strain 0.2 --steps 10 --rate 1e3 --temperature 600)
set_tests_properties(cli.point_csv_johnson_cook PROPERTIES
  PASS_REGULAR_EXPRESSION "^step,strain,pressure,sigma_eq,D,dP_bulk,plastic_strain,temperature\n0,0,0,0,0,0,0,600\n")
shard_cli_input_error(point_temperature_not_jc "--temperature" point b4c --path uniaxial_strain --strain 0.01 --temperature 600)

# README.md and docs/: every link and figure resolves, nothing points outside the repository,
# and no development history ("issue N", "session") in user documents.
find_program(SHARD_DOCS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(SHARD_DOCS_PYTHON)
  add_test(NAME docs.links_and_no_history
           COMMAND ${SHARD_DOCS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs.links_and_no_history PROPERTIES LABELS "cli;docs")
endif()
