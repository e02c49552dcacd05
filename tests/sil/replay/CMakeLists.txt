# replay.html in a real browser: headless Chromium (Debian's chromium,
# installed by `make deps`) plays a short run of exp1 to t = 30 s and the
# page's state and a screenshot must put the robots where robot_*.csv says.
add_test(NAME sil_run_replay_in_chromium
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_replay.py
                 --sil-run $<TARGET_FILE:sil_run>
                 --scenario ${PROJECT_SOURCE_DIR}/scenarios/exp1.yaml
                 --work ${CMAKE_CURRENT_BINARY_DIR}/chromium)
# Chromium's start-up is slow on a loaded machine: a generous bound, and
# no sanitizer build (the browser is the slow part, not our code).
set_tests_properties(sil_run_replay_in_chromium PROPERTIES
                     LABELS no-sanitize TIMEOUT 1800)
