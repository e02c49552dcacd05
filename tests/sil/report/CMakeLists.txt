# Tests of sil_report. Each test works in its own scratch folder under the
# build tree, so they never depend on the current directory and can run in
# parallel.
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)

foreach(part json result atomic traj snapshot out_dir)
  set(t test_report_${part})
  khepera_test(${t} ${t}.c report_test_util.c
               LIBS sil_report PkgConfig::LIBPNG m)
  khepera_c11(${t})
  target_compile_definitions(${t} PRIVATE
    _POSIX_C_SOURCE=200809L
    REPORT_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch/${part}")
endforeach()
