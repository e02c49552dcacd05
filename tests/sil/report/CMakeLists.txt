# Tests of sil_report. Each test works in its own scratch folder under the
# build tree, so they never depend on the current directory and can run in
# parallel.
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
find_package(GIF REQUIRED)

foreach(part json result atomic traj snapshot replay animation)
  set(t test_report_${part})
  khepera_test(${t} ${t}.c report_test_util.c
               LIBS sil_report PkgConfig::LIBPNG GIF::GIF m)
  khepera_c11(${t})
  target_compile_definitions(${t} PRIVATE
    _POSIX_C_SOURCE=200809L
    REPORT_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch/${part}")
endforeach()

# Text goes through fontconfig, which keeps a little memory to the end
# (fontconfig.lsan.supp says what); only its own allocations are let go.
set_tests_properties(test_report_snapshot test_report_animation PROPERTIES
  ENVIRONMENT "CMOCKA_MESSAGE_OUTPUT=stdout;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/fontconfig.lsan.supp:print_suppressions=0")
