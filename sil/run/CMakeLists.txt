# sil_run: the simulator's command, and sil_bench, its benchmark.
find_package(Threads REQUIRED)
add_library(sil_sim STATIC sim.c sim_faults.c progress.c replay_watch.c)
target_include_directories(sil_sim PUBLIC ${PROJECT_SOURCE_DIR}/sil)
target_link_libraries(sil_sim PUBLIC firmware sil_world sil_camera sil_bus
                      sil_report sil_scenario Threads::Threads m)
khepera_c11(sil_sim)

add_library(sil_cli STATIC cli.c)
target_include_directories(sil_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sil_cli PRIVATE m)
khepera_c11(sil_cli)

add_executable(sil_run sil_run.c serve.c)
target_link_libraries(sil_run PRIVATE sil_sim sil_cli)
khepera_c11(sil_run)
if(KHEPERA_SANITIZE)
  # OSMesa's known leak must not turn a successful run into exit 1.
  target_sources(sil_run PRIVATE lsan_suppressions.c)
endif()

add_executable(sil_bench sil_bench.c bench_startup.c)
target_link_libraries(sil_bench PRIVATE sil_sim)
khepera_c11(sil_bench)
target_compile_definitions(sil_bench PRIVATE SOURCE_DIR="${PROJECT_SOURCE_DIR}")
