# The Guide-Based OBP controller. Includes only hal.h and the C library.
add_library(firmware STATIC
  src/fsm.c
  src/fw_params.c
  src/fw_rng.c
  src/perception.c
  src/motion.c
  src/mode.c
  src/obp.c
  src/guide.c
  src/fw.c)
target_include_directories(firmware PUBLIC interface ${PROJECT_SOURCE_DIR}/hal)
target_link_libraries(firmware PRIVATE m)
khepera_c99(firmware)
# Every implicit float-to-double promotion is a double-precision library
# call on the robot's soft-float ARM: the firmware writes each one out.
target_compile_options(firmware PRIVATE -Wdouble-promotion)
