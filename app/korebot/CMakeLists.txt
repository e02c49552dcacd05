# The robot program khepera_fw: the vehicle's main over the robot HAL
# (hal/korebot) and the firmware. C99 for K-Team's GCC 4.1. docs/korebot.md.
add_library(khepera_fw_args STATIC khepera_fw_args.c)
target_include_directories(khepera_fw_args PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(khepera_fw_args PUBLIC hal_korebot)
khepera_c99(khepera_fw_args)

add_executable(khepera_fw khepera_fw.c)
target_link_libraries(khepera_fw PRIVATE khepera_fw_args hal_korebot firmware)
khepera_c99(khepera_fw)
