# sil_report: what a run leaves in its --out folder (result.json, CSV
# trajectories, PNG snapshots), every file written whole. API: report.h.
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)

add_library(sil_report STATIC
  atomic_file.c
  errmsg.c
  json.c
  make_dir.c
  numfmt.c
  out_dir.c
  png_file.c
  raster.c
  render.c
  result.c
  snapshot.c
  strbuf.c
  traj.c
  traj_csv.c
)
khepera_c11(sil_report)
target_include_directories(sil_report PUBLIC ${PROJECT_SOURCE_DIR}/sil
                                             ${PROJECT_SOURCE_DIR}/hal)
# fsync(), fdopen() and friends are POSIX, hidden by -std=c11.
target_compile_definitions(sil_report PRIVATE _POSIX_C_SOURCE=200809L)
# render.c draws from scenario.h, which holds struct fw_params.
target_link_libraries(sil_report PRIVATE PkgConfig::LIBPNG firmware m)
