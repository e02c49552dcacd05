# The firmware's unit tests, on the fake HAL.
add_library(fw_test_rig STATIC rig.c)
target_link_libraries(fw_test_rig PUBLIC firmware fake_hal PkgConfig::CMOCKA)
khepera_c99(fw_test_rig)

foreach(t test_fsm test_braitenberg test_bad_input test_perception test_mode_transitions
          test_obp_transitions test_guide_transitions test_actions test_params
          test_motion)
  khepera_test(${t} ${t}.c LIBS fw_test_rig firmware fake_hal m)
  khepera_c99(${t})
endforeach()

# The firmware keeps no writable data: many robots share one process.
add_test(NAME firmware_has_no_writable_data
         COMMAND ${CMAKE_COMMAND} -DOBJDUMP=${CMAKE_OBJDUMP} -DLIB=$<TARGET_FILE:firmware>
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_no_writable_data.cmake)
set_tests_properties(firmware_has_no_writable_data PROPERTIES LABELS no-sanitize)

# Only hal.h and the C library may be included by firmware sources.
add_test(NAME firmware_includes_only_hal_and_libc
         COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/firmware
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_firmware_includes.cmake)
