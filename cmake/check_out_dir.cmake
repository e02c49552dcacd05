# What sil_run leaves in an --out folder used before, or after a failure.
#   MODE=reuse:   an earlier run's files (and a stranger's) are in WORK;
#                 a 2-robot run must remove its own kind and keep the rest.
#   MODE=snapshots: --snapshot-every 0.3 --until 3 gives 11 snapshots
#                 (0, 0.3, ... 3.0 s), each its own file, in time order.
#   MODE=partial: files larger than 2000 bytes cannot be written (EXEC_WITH
#                 sets RLIMIT_FSIZE): the run fails (exit 3), leaves no
#                 result.json (the mark of a complete run) and no
#                 temporary files.
# SIL_RUN, SCENARIO, WORK, EXEC_WITH are given by the test.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

if(MODE STREQUAL "reuse")
  foreach(f robot_7.csv result.json object.csv overview.png
            snapshot_000099.png snapshot_00000001.500.png robot_1.csv.tmp.99)
    file(WRITE ${WORK}/${f} "old run\n")
  endforeach()
  foreach(f notes.txt robot_notes.csv result.json.bak snapshot.png)
    file(WRITE ${WORK}/${f} "not sil_run's\n")
  endforeach()
  execute_process(COMMAND ${SIL_RUN} ${SCENARIO} --robots 2 --until 1 --quiet
                          --out ${WORK}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 1)
    message(FATAL_ERROR "exit status ${rc}, expected 1 (time limit):\n${out}")
  endif()
  foreach(f robot_7.csv overview.png snapshot_000099.png
            snapshot_00000001.500.png robot_1.csv.tmp.99)
    if(EXISTS ${WORK}/${f})
      message(FATAL_ERROR "${f} of the earlier run is still there")
    endif()
  endforeach()
  foreach(f notes.txt robot_notes.csv result.json.bak snapshot.png)
    if(NOT EXISTS ${WORK}/${f})
      message(FATAL_ERROR "${f} is not sil_run's, yet it was removed")
    endif()
  endforeach()
  foreach(f robot_0.csv robot_1.csv object.csv)
    file(READ ${WORK}/${f} body)
    if(NOT body MATCHES "^t,x,y")
      message(FATAL_ERROR "${f} is not this run's:\n${body}")
    endif()
  endforeach()
  file(READ ${WORK}/result.json json)
  string(JSON robots GET "${json}" robots)
  if(NOT robots EQUAL 2)
    message(FATAL_ERROR "result.json is not this run's:\n${json}")
  endif()
elseif(MODE STREQUAL "snapshots")
  execute_process(COMMAND ${SIL_RUN} ${SCENARIO} --robots 2 --until 3 --quiet
                          --out ${WORK} --snapshot-every 0.3
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 1)
    message(FATAL_ERROR "exit status ${rc}, expected 1 (time limit):\n${out}")
  endif()
  file(GLOB snaps RELATIVE ${WORK} ${WORK}/snapshot_*.png)
  list(SORT snaps)
  set(expected snapshot_00000000.000.png snapshot_00000000.300.png
      snapshot_00000000.600.png snapshot_00000000.900.png
      snapshot_00000001.200.png snapshot_00000001.500.png
      snapshot_00000001.800.png snapshot_00000002.100.png
      snapshot_00000002.400.png snapshot_00000002.700.png
      snapshot_00000003.000.png)
  if(NOT snaps STREQUAL expected)
    message(FATAL_ERROR "snapshots:\n${snaps}\nexpected:\n${expected}")
  endif()
elseif(MODE STREQUAL "partial")
  execute_process(COMMAND ${EXEC_WITH} --file-size-limit 2000 ${SIL_RUN}
                          ${SCENARIO} --robots 1 --until 30 --quiet --out ${WORK}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 3)
    message(FATAL_ERROR "exit status ${rc}, expected 3 (run failed):\n${out}")
  endif()
  if(NOT out MATCHES "robot_0.csv: File too large")
    message(FATAL_ERROR "the message does not say what failed:\n${out}")
  endif()
  if(EXISTS ${WORK}/result.json)
    message(FATAL_ERROR "result.json written for an incomplete run:\n${out}")
  endif()
else()
  message(FATAL_ERROR "MODE must be reuse or partial")
endif()
file(GLOB leftovers ${WORK}/*.tmp.*)
if(leftovers)
  message(FATAL_ERROR "temporary files left behind: ${leftovers}")
endif()
message(STATUS "${out}")
