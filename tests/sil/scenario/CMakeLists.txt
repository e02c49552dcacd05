# Tests of sil/scenario: the shipped scenarios, every class of bad file,
# robot placement. Fixture files are written into this build folder.
set(scenario_test_defs
  SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
  SCENARIO_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}"
)

foreach(t test_scenario_shipped test_scenario_errors test_scenario_place
          test_scenario_firmware test_scenario_faults)
  khepera_test(${t} ${t}.c scenario_fixture.c LIBS sil_scenario m)
  khepera_c11(${t})
  target_compile_definitions(${t} PRIVATE ${scenario_test_defs})
endforeach()
