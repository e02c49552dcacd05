# sil_report: what a run leaves in its --out folder (result.json, CSV
# trajectories, PNG snapshots, replay.html), every file written whole.
# API: report.h, replay.h.
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
# Snapshots are drawn with cairo (shapes, anti-aliasing, text).
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# run.gif, the animated summary of the snapshots (giflib has no .pc file).
find_package(GIF REQUIRED)

# The replay page is plain HTML/CSS/JS in replay/; this step builds it into
# the library as C strings (replay_template.c), redone when a file changes.
set(replay_parts ${CMAKE_CURRENT_SOURCE_DIR}/replay/replay.html
                 ${CMAKE_CURRENT_SOURCE_DIR}/replay/replay.css
                 ${CMAKE_CURRENT_SOURCE_DIR}/replay/replay.js)
string(REPLACE ";" "|" replay_files "${replay_parts}")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/replay_template.c
  COMMAND ${CMAKE_COMMAND}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/replay_template.c
          "-DNAMES=report_replay_html|report_replay_css|report_replay_js"
          "-DFILES=${replay_files}"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${replay_parts} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Building the replay page into sil_report"
  VERBATIM)

add_library(sil_report STATIC
  animation.c
  atomic_file.c
  errmsg.c
  json.c
  make_dir.c
  numfmt.c
  png_file.c
  raster.c
  render.c
  replay.c
  ${CMAKE_CURRENT_BINARY_DIR}/replay_template.c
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
target_link_libraries(sil_report PUBLIC PkgConfig::CAIRO
                      PRIVATE PkgConfig::LIBPNG GIF::GIF firmware m)
