# sil_run as a user runs it: command line, exit codes, results, determinism.
khepera_test(test_cli test_cli.c LIBS sil_cli)
khepera_c11(test_cli)

set(check ${PROJECT_SOURCE_DIR}/cmake/run_and_check.cmake)
set(scen ${PROJECT_SOURCE_DIR}/scenarios)
set(work ${CMAKE_CURRENT_BINARY_DIR})

add_test(NAME sil_run_help COMMAND ${CMAKE_COMMAND}
         -DCMD=$<TARGET_FILE:sil_run>|--help -DRC=0 -DOUT=usage:.*--snapshot-every
         -P ${check})
add_test(NAME sil_run_missing_scenario COMMAND ${CMAKE_COMMAND}
         -DCMD=$<TARGET_FILE:sil_run>|${work}/no-such.yaml -DRC=2 -DOUT=no-such.yaml
         -P ${check})
add_test(NAME sil_run_bad_option COMMAND ${CMAKE_COMMAND}
         -DCMD=$<TARGET_FILE:sil_run>|${scen}/exp1.yaml|--robots|many -DRC=2
         -DOUT=--robots -P ${check})

# Same seed, same result.json (but for wall time), bit for bit.
add_test(NAME sil_run_is_deterministic COMMAND ${CMAKE_COMMAND}
         -DSIL_RUN=$<TARGET_FILE:sil_run> -DSCENARIO=${scen}/exp2.yaml
         -DWORK=${work}/determinism -P ${PROJECT_SOURCE_DIR}/cmake/check_determinism.cmake)

# A short full run of exp1 that reaches Home (exit 0), with every output.
add_test(NAME sil_run_exp1_reaches_home COMMAND ${CMAKE_COMMAND}
         -DCMD=$<TARGET_FILE:sil_run>|${scen}/exp1.yaml|--seed|1|--quiet|--out|${work}/exp1|--snapshot-every|60
         -DRC=0 -DOUT=success -DFILES=${work}/exp1/result.json|${work}/exp1/object.csv|${work}/exp1/robot_0.csv|${work}/exp1/overview.png|${work}/exp1/replay.html|${work}/exp1/run.gif
         -P ${check})
# --threads 1, 2 and 3 give the same result, bit for bit.
add_test(NAME sil_run_threads_same_result COMMAND ${CMAKE_COMMAND}
         -DSIL_RUN=$<TARGET_FILE:sil_run> -DSCENARIO=${scen}/exp3.yaml
         -DWORK=${work}/threads -P ${PROJECT_SOURCE_DIR}/cmake/check_threads.cmake)
add_test(NAME sil_run_bad_threads COMMAND ${CMAKE_COMMAND}
         -DCMD=$<TARGET_FILE:sil_run>|${scen}/exp1.yaml|--threads|0 -DRC=2
         -DOUT=--threads -P ${check})
set_tests_properties(sil_run_exp1_reaches_home sil_run_is_deterministic
                     sil_run_threads_same_result PROPERTIES
                     LABELS no-sanitize TIMEOUT 600)

# Ctrl-C: exit 130, and every result still written whole, marked so.
add_test(NAME sil_run_interrupt_keeps_results COMMAND ${CMAKE_COMMAND}
         -DSIL_RUN=$<TARGET_FILE:sil_run> -DSCENARIO=${scen}/exp3.yaml
         -DWORK=${work}/interrupted -P ${PROJECT_SOURCE_DIR}/cmake/check_interrupt.cmake)
set_tests_properties(sil_run_interrupt_keeps_results PROPERTIES LABELS no-sanitize)

# The LCM event log holds the sensor messages (lcm-logplayer can read it).
add_test(NAME sil_run_writes_lcm_log COMMAND ${CMAKE_COMMAND}
         -DCMD=$<TARGET_FILE:sil_run>|${scen}/exp1.yaml|--until|2|--quiet|--lcm-log|${work}/exp1.lcmlog
         -DRC=1 -DFILES=${work}/exp1.lcmlog
         -DFILE_CONTAINS=${work}/exp1.lcmlog|KHEPERA5/SENSORS -P ${check})

# An --out that cannot be a folder fails at once (exit 3), before any run.
add_test(NAME sil_run_bad_out_dir COMMAND ${CMAKE_COMMAND}
         -DCMD=$<TARGET_FILE:sil_run>|${scen}/exp1.yaml|--quiet|--out|${PROJECT_SOURCE_DIR}/README.md/out
         -DRC=3 -DOUT=README.md -P ${check})

# Faults in a whole run: a death stops a robot, random deaths follow the
# seed, result.json lists them, --robots cannot drop a faulty robot.
add_test(NAME sil_run_faults COMMAND /usr/bin/python3
         ${CMAKE_CURRENT_SOURCE_DIR}/check_faults_run.py $<TARGET_FILE:sil_run>
         ${work}/faults)
set_tests_properties(sil_run_faults PROPERTIES LABELS no-sanitize)
