# The shared HAL code: line-camera segmentation.
khepera_test(test_blob test_blob.c LIBS hal_common)
khepera_c99(test_blob)

# Nothing under hal/ includes a firmware or simulator header: the robot
# program that ties the firmware to the robot HAL lives in app/korebot/.
add_test(NAME hal_includes_no_firmware
         COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/hal
                 -DFIRMWARE=${PROJECT_SOURCE_DIR}/firmware/interface
                 -DSIL=${PROJECT_SOURCE_DIR}/sil
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_hal_includes.cmake)
