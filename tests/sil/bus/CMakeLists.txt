# The LCM sensor bus and the simulator's HAL (sil/bus, docs/lcm.md).
khepera_test(test_sensor_bus test_sensor_bus.c LIBS sil_bus hal_common m)
khepera_c11(test_sensor_bus)

khepera_test(test_sim_hal test_sim_hal.c LIBS sil_bus m)
khepera_c11(test_sim_hal)

khepera_test(test_bus_log test_bus_log.c LIBS sil_bus sil_lcm_types)
khepera_c11(test_bus_log)
# The log is written into this test's own build folder, whatever the
# current directory.
target_compile_definitions(test_bus_log PRIVATE
                           BUS_LOG_DIR="${CMAKE_CURRENT_BINARY_DIR}")

khepera_test(test_sim_hal_faults test_sim_hal_faults.c LIBS sil_bus m)
khepera_c11(test_sim_hal_faults)
