# Start SIL_RUN on SCENARIO with --out WORK, send it SIGINT once its first
# snapshot shows the run has begun (INTERRUPT, the helper script, waits for
# it: no guess of how long start-up takes), and check that it exits 130 and
# leaves a complete result.json (it parses) marked interrupted, plus the
# trajectories.
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND sh ${INTERRUPT} ${WORK} snapshot_ ${SIL_RUN} ${SCENARIO}
                        --quiet --out ${WORK} --snapshot-every 5
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 130)
  message(FATAL_ERROR "exit status ${rc}, expected 130 (interrupted):\n${out}")
endif()
if(NOT out MATCHES "interrupted")
  message(FATAL_ERROR "the summary does not say interrupted:\n${out}")
endif()
file(READ ${WORK}/result.json json)
string(JSON interrupted ERROR_VARIABLE jerr GET "${json}" interrupted)
if(jerr)
  message(FATAL_ERROR "result.json does not parse: ${jerr}\n${json}")
endif()
string(JSON success GET "${json}" success)
if(NOT interrupted OR success)
  message(FATAL_ERROR "result.json should say interrupted, not success:\n${json}")
endif()
if(NOT EXISTS ${WORK}/robot_0.csv OR NOT EXISTS ${WORK}/object.csv)
  message(FATAL_ERROR "trajectories were not written")
endif()
file(GLOB leftovers ${WORK}/*.tmp.*)
if(leftovers)
  message(FATAL_ERROR "temporary files left behind: ${leftovers}")
endif()
message(STATUS "interrupted cleanly:\n${out}")
