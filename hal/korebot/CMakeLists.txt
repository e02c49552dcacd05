# The robot HAL (hal.h over the Khepera III's I2C devices, V4L2 and
# CLOCK_MONOTONIC) and its control loop; the program that runs the firmware
# on it is app/korebot/khepera_fw. C99 for K-Team's GCC 4.1. docs/korebot.md.
include(CheckSymbolExists)

add_library(hal_korebot STATIC
  kb_i2c_dev.c
  kb_line.c
  kb_loop.c
  kb_sysfs.c
  kb_v4l2.c
  kh3_dspic.c
  kh3_motor.c
  korebot_hal.c)
target_include_directories(hal_korebot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hal_korebot PUBLIC hal_common PRIVATE m)
khepera_c99(hal_korebot)

# Old C libraries (glibc before 2.17, as on Angstrom) keep clock_gettime
# and clock_nanosleep in librt.
set(CMAKE_REQUIRED_DEFINITIONS -D_POSIX_C_SOURCE=200112L)
check_symbol_exists(clock_nanosleep time.h KOREBOT_CLOCK_IN_LIBC)
unset(CMAKE_REQUIRED_DEFINITIONS)
if(NOT KOREBOT_CLOCK_IN_LIBC)
  target_link_libraries(hal_korebot PUBLIC rt)
endif()
