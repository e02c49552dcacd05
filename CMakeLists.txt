cmake_minimum_required(VERSION 3.18)
project(khepera_swarm C)

# KHEPERA_PLATFORM selects what is built:
#   sil     - firmware, shared HAL code, the simulator and every host test
#   korebot - firmware, shared HAL code, the robot HAL, the robot program
#             app/korebot/khepera_fw and the tests that run under QEMU (use
#             with cmake/korebot-toolchain.cmake)
set(KHEPERA_PLATFORM "sil" CACHE STRING "sil or korebot")
set_property(CACHE KHEPERA_PLATFORM PROPERTY STRINGS sil korebot)
option(KHEPERA_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

add_compile_options(-Wall -Wextra -Werror -Wshadow -Wmissing-prototypes
                    -Wstrict-prototypes)
# -Wconversion everywhere: every implicit conversion that may change a value
# (double to float, to a narrower or an unsigned integer) is written out as a
# cast. GCC before 4.3 (K-Team's 4.1) gives the flag another meaning: a
# warning for every argument a prototype converts.
if(NOT (CMAKE_C_COMPILER_ID STREQUAL "GNU" AND CMAKE_C_COMPILER_VERSION VERSION_LESS 4.3))
  add_compile_options(-Wconversion)
endif()
if(KHEPERA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/c99_target.cmake)

enable_testing()

add_subdirectory(hal)
add_subdirectory(firmware)

if(KHEPERA_PLATFORM STREQUAL "sil")
  add_subdirectory(sil)
elseif(KHEPERA_PLATFORM STREQUAL "korebot")
  add_subdirectory(hal/korebot)
  add_subdirectory(app/korebot)
else()
  message(FATAL_ERROR "KHEPERA_PLATFORM must be sil or korebot, not '${KHEPERA_PLATFORM}'")
endif()

add_subdirectory(tests)
