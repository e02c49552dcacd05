# sil_scenario: scenario files (YAML, docs/scenarios.md), their validation
# and the placement of the robots at the start.
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)

add_library(sil_scenario STATIC
  fw_param_table.c
  scenario.c
  scenario_error.c
  scenario_faults.c
  scenario_geometry.c
  scenario_limits.c
  scenario_place.c
  scenario_read.c
  scenario_read_faults.c
  scenario_read_firmware.c
  scenario_read_obstacles.c
  scenario_read_robots.c
  scenario_validate.c
  yaml_file.c
  yaml_value.c
)
khepera_c11(sil_scenario)
target_include_directories(sil_scenario PUBLIC
  ${PROJECT_SOURCE_DIR}/sil
  ${PROJECT_SOURCE_DIR}/hal
)
# The firmware section sets struct fw_params (firmware/interface).
target_link_libraries(sil_scenario PUBLIC firmware PRIVATE PkgConfig::YAML m)
