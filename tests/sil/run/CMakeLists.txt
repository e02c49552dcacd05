# sil_run as a user runs it: command line, exit codes, results, determinism.
khepera_test(test_cli test_cli.c LIBS sil_cli)
khepera_c11(test_cli)
# progress.c alone, with the firmware (for state names) on the test HAL.
khepera_test(test_progress test_progress.c ${PROJECT_SOURCE_DIR}/sil/run/progress.c
             LIBS firmware fake_hal)
target_include_directories(test_progress PRIVATE ${PROJECT_SOURCE_DIR}/sil)
khepera_c11(test_progress)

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
         -DWORK=${work}/interrupted
         -DINTERRUPT=${CMAKE_CURRENT_SOURCE_DIR}/interrupt_when_started.sh
         -P ${PROJECT_SOURCE_DIR}/cmake/check_interrupt.cmake)
set_tests_properties(sil_run_interrupt_keeps_results PROPERTIES LABELS no-sanitize)

# Ctrl-C during start-up (already pending when sil_run starts): exit 130
# with a summary, and no --out folder, since nothing ran.
add_executable(exec_with exec_with.c)
khepera_c11(exec_with)
add_test(NAME sil_run_interrupt_at_start COMMAND ${CMAKE_COMMAND}
         -DCMD=$<TARGET_FILE:exec_with>|--sigint-pending|$<TARGET_FILE:sil_run>|${scen}/exp1.yaml|--quiet|--out|${work}/interrupted-at-start
         -DRC=130 -DOUT=interrupted.*seed -DCLEAN=${work}/interrupted-at-start
         -DABSENT=${work}/interrupted-at-start
         -P ${check})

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
# An existing folder that cannot be written fails before the run (exit 3,
# no summary line: nothing ran).
add_test(NAME sil_run_out_dir_unwritable COMMAND ${CMAKE_COMMAND}
         -DCMD=$<TARGET_FILE:sil_run>|${scen}/exp1.yaml|--quiet|--until|5|--out|/proc/self
         -DRC=3 -DOUT=--out.folder.cannot.be.used:.*/proc/self -DNOT_OUT=seed
         -P ${check})

# A folder name that fits, but leaves no room for the run's longest file
# name (its temporary, result.json.tmp.<pid>): refused before the run too.
string(LENGTH "${work}/long" long_used)
set(long_dir ${work}/long)
math(EXPR long_left "4083 - ${long_used}")
while(long_left GREATER 0)
  if(long_left GREATER 201)
    string(REPEAT "d" 200 part)
  else()
    math(EXPR part_len "${long_left} - 1")
    string(REPEAT "d" ${part_len} part)
  endif()
  string(APPEND long_dir "/${part}")
  string(LENGTH "${long_dir}" long_used)
  math(EXPR long_left "4083 - ${long_used}")
endwhile()
add_test(NAME sil_run_out_dir_too_long COMMAND ${CMAKE_COMMAND}
         -DCMD=$<TARGET_FILE:sil_run>|${scen}/exp1.yaml|--quiet|--until|5|--out|${long_dir}
         -DRC=3 -DOUT=result.json.in.a.4083-byte.folder.name -DNOT_OUT=seed
         -DCLEAN=${work}/long -P ${check})

# A folder used before: the old run's files go, nobody else's.
add_test(NAME sil_run_out_dir_reused COMMAND ${CMAKE_COMMAND}
         -DSIL_RUN=$<TARGET_FILE:sil_run> -DSCENARIO=${scen}/exp1.yaml
         -DWORK=${work}/reused -DMODE=reuse
         -P ${PROJECT_SOURCE_DIR}/cmake/check_out_dir.cmake)

# A file that cannot be written (as on a full disk): exit 3, no
# result.json, no temporary files.
add_test(NAME sil_run_out_dir_write_fails COMMAND ${CMAKE_COMMAND}
         -DSIL_RUN=$<TARGET_FILE:sil_run> -DSCENARIO=${scen}/exp1.yaml
         -DWORK=${work}/partial -DMODE=partial
         -DEXEC_WITH=$<TARGET_FILE:exec_with>
         -P ${PROJECT_SOURCE_DIR}/cmake/check_out_dir.cmake)

# Snapshots under a second apart: a file each, named in time order.
add_test(NAME sil_run_snapshots_sub_second COMMAND ${CMAKE_COMMAND}
         -DSIL_RUN=$<TARGET_FILE:sil_run> -DSCENARIO=${scen}/exp1.yaml
         -DWORK=${work}/sub-second -DMODE=snapshots
         -P ${PROJECT_SOURCE_DIR}/cmake/check_out_dir.cmake)

# Times whose step count would overflow: refused as bad usage (exit 2).
add_test(NAME sil_run_until_too_large COMMAND ${CMAKE_COMMAND}
         -DCMD=$<TARGET_FILE:sil_run>|${scen}/exp1.yaml|--until|1e17
         -DRC=2 -DOUT=--until:.*more.than.1e\\+07 -P ${check})
add_test(NAME sil_run_snapshot_every_too_large COMMAND ${CMAKE_COMMAND}
         -DCMD=$<TARGET_FILE:sil_run>|${scen}/exp1.yaml|--until|1|--out|${work}/huge-snap|--snapshot-every|1e308
         -DRC=2 -DOUT=--snapshot-every:.*more.than -DABSENT=${work}/huge-snap
         -DCLEAN=${work}/huge-snap -P ${check})

# Options sil_run does not know, and numbers with a blank or a sign.
add_test(NAME sil_run_unknown_short_option COMMAND ${CMAKE_COMMAND}
         -DCMD=$<TARGET_FILE:sil_run>|${scen}/exp1.yaml|-x
         -DRC=2 -DOUT=unknown.option.'-x' -P ${check})
add_test(NAME sil_run_seed_with_blank_and_minus COMMAND ${CMAKE_COMMAND}
         "-DCMD=$<TARGET_FILE:sil_run>|${scen}/exp1.yaml|--seed| -18446744073709551615"
         -DRC=2 -DOUT=--seed -P ${check})

# An LCM log that cannot be written: the message says what and why.
add_test(NAME sil_run_lcm_log_fails COMMAND ${CMAKE_COMMAND}
         -DCMD=$<TARGET_FILE:sil_run>|${scen}/exp1.yaml|--until|2|--quiet|--lcm-log|/dev/full
         -DRC=3 "-DOUT=cannot write the LCM log: No space left on device" -P ${check})

# A short successful run exits 0 with its summary, in the sanitizer build
# too (sil_run carries OSMesa's leak suppression there itself).
add_test(NAME sil_run_short_success COMMAND ${CMAKE_COMMAND}
         -DCMD=$<TARGET_FILE:sil_run>|${CMAKE_CURRENT_SOURCE_DIR}/near_home.yaml|--quiet
         -DRC=0 -DOUT=near_home:.success.*real.time -P ${check})

# sil_run --serve: forked runs give the files of runs alone, bit for bit;
# a bad request, a stop and the end of input behave.
add_test(NAME sil_run_serve_same_result COMMAND /usr/bin/python3
         ${CMAKE_CURRENT_SOURCE_DIR}/check_serve.py $<TARGET_FILE:sil_run>
         ${scen} ${work}/serve)
set_tests_properties(sil_run_serve_same_result PROPERTIES LABELS no-sanitize
                     TIMEOUT 600)
