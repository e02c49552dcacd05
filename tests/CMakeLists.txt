# Unit and integration tests (CMocka), run by CTest.
find_package(PkgConfig REQUIRED)
if(KHEPERA_PLATFORM STREQUAL "korebot" AND CMAKE_CROSSCOMPILING)
  # The robot's tests link an armel CMocka unpacked into the build folder by
  # scripts/korebot-sysroot.sh (docs/korebot.md); they run under QEMU.
  set(KOREBOT_CMOCKA_SYSROOT "${CMAKE_BINARY_DIR}/korebot-sysroot" CACHE PATH
      "Sysroot holding CMocka built for the robot's C library")
  if(NOT EXISTS "${KOREBOT_CMOCKA_SYSROOT}/usr/include/cmocka.h")
    if(KOREBOT_SDK)
      message(STATUS "K-Team toolchain: no CMocka for its C library, so "
                     "no tests (give KOREBOT_CMOCKA_SYSROOT to build them)")
      return()
    endif()
    execute_process(COMMAND sh "${PROJECT_SOURCE_DIR}/scripts/korebot-sysroot.sh"
                            "${KOREBOT_CMOCKA_SYSROOT}" RESULT_VARIABLE korebot_sysroot_rc)
    if(NOT korebot_sysroot_rc EQUAL 0)
      message(FATAL_ERROR "scripts/korebot-sysroot.sh failed: no armel CMocka")
    endif()
  endif()
  file(GLOB korebot_cmocka_pc "${KOREBOT_CMOCKA_SYSROOT}/usr/lib/*/pkgconfig/cmocka.pc")
  get_filename_component(korebot_pc_dir "${korebot_cmocka_pc}" DIRECTORY)
  get_filename_component(korebot_lib_dir "${korebot_pc_dir}" DIRECTORY)
  set(ENV{PKG_CONFIG_LIBDIR} "${korebot_pc_dir}")
  set(ENV{PKG_CONFIG_SYSROOT_DIR} "${KOREBOT_CMOCKA_SYSROOT}")
  list(APPEND CMAKE_FIND_ROOT_PATH "${KOREBOT_CMOCKA_SYSROOT}")
  if(CMAKE_CROSSCOMPILING_EMULATOR)
    list(APPEND CMAKE_CROSSCOMPILING_EMULATOR -E "LD_LIBRARY_PATH=${korebot_lib_dir}")
  endif()
endif()
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)

# khepera_test(name sources... LIBS libs...): one CMocka executable = one test.
function(khepera_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE PkgConfig::CMOCKA ${T_LIBS})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "CMOCKA_MESSAGE_OUTPUT=stdout")
endfunction()

add_subdirectory(fake_hal)
add_subdirectory(hal)
add_subdirectory(firmware)

if(KHEPERA_PLATFORM STREQUAL "sil")
  # Every C file follows .clang-format (clang-format 14, make deps installs it).
  find_program(CLANG_FORMAT NAMES clang-format-14 clang-format REQUIRED)
  add_test(NAME c_files_follow_clang_format
           COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${CLANG_FORMAT}
                   -DROOT=${PROJECT_SOURCE_DIR}
                   -P ${PROJECT_SOURCE_DIR}/cmake/check_format.cmake)
  set_tests_properties(c_files_follow_clang_format PROPERTIES LABELS no-sanitize)
  # cppcheck over firmware/, hal/ and sil/: warnings, portability and
  # performance; a finding fails the test (suppress inline, saying why).
  find_program(CPPCHECK cppcheck REQUIRED)
  add_test(NAME cppcheck_is_clean
           COMMAND ${CPPCHECK} --quiet --error-exitcode=1 --inline-suppr
                   --enable=warning,portability,performance
                   -I ${PROJECT_SOURCE_DIR}/firmware/interface
                   -I ${PROJECT_SOURCE_DIR}/hal -I ${PROJECT_SOURCE_DIR}/sil
                   ${PROJECT_SOURCE_DIR}/firmware ${PROJECT_SOURCE_DIR}/hal
                   ${PROJECT_SOURCE_DIR}/sil)
  set_tests_properties(cppcheck_is_clean PROPERTIES LABELS no-sanitize)
  # No if(EXISTS): a renamed folder must fail the build, not drop its tests.
  foreach(part scenario world camera bus report run replay)
    add_subdirectory(sil/${part})
  endforeach()
  # sil_campaign (Python, Debian's /usr/bin/python3): its unit tests with
  # a fake sil_run and the built one, and a real private Slurm cluster.
  set(campaign_dir ${PROJECT_SOURCE_DIR}/tools/campaign)
  add_test(NAME sil_campaign_unit
           COMMAND /usr/bin/python3 -m unittest discover -s ${campaign_dir}/tests
                   -t ${campaign_dir})
  set_tests_properties(sil_campaign_unit PROPERTIES LABELS no-sanitize TIMEOUT 600
                       ENVIRONMENT "SIL_RUN=$<TARGET_FILE:sil_run>;MPLBACKEND=Agg")
  add_test(NAME sil_campaign_slurm
           COMMAND sh ${campaign_dir}/tests/slurm_cluster_test.sh
                   ${campaign_dir}/sil_campaign $<TARGET_FILE:sil_run>
                   ${PROJECT_SOURCE_DIR}/scenarios/exp1.yaml)
  set_tests_properties(sil_campaign_slurm PROPERTIES LABELS no-sanitize TIMEOUT 900
                       SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
  add_subdirectory(tools/mapgen)
elseif(KHEPERA_PLATFORM STREQUAL "korebot")
  add_subdirectory(korebot)
endif()
