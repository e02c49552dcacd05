# The robot HAL's tests: the dsPIC and motor controllers behind a test
# double of the byte transport (fake_kh3), cross-built and run under QEMU
# in the korebot configuration (docs/korebot.md).
add_library(fake_kh3 STATIC fake_kh3.c)
target_include_directories(fake_kh3 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fake_kh3 PUBLIC hal_korebot)
khepera_c99(fake_kh3)

foreach(t test_kh3_dspic test_kh3_motor test_korebot_hal test_kb_line
          test_kb_loop test_kb_io)
  khepera_test(${t} ${t}.c LIBS fake_kh3 hal_korebot m)
  khepera_c99(${t})
  # scratch files go to the build folder, whatever the current directory
  target_compile_definitions(${t} PRIVATE
    KOREBOT_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")
endforeach()

# the real firmware on the robot HAL
khepera_test(test_korebot_fw test_korebot_fw.c LIBS fake_kh3 hal_korebot
             firmware m)
khepera_c99(test_korebot_fw)

# the robot program's command line (app/korebot)
khepera_test(test_khepera_fw_args test_khepera_fw_args.c LIBS khepera_fw_args
             hal_korebot m)
khepera_c99(test_khepera_fw_args)
