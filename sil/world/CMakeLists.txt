# sil_world: the ODE world, its bodies and the IR/sonar sensor models.
# GLOBAL: the tests link sil_world from another directory.
pkg_check_modules(SIL_WORLD_ODE REQUIRED IMPORTED_TARGET GLOBAL ode)

add_library(sil_world STATIC
  world.c
  drive.c
  ray.c
  ir.c
  sonar.c
  sense.c
  scene.c
  rng.c)
target_include_directories(sil_world PUBLIC ${PROJECT_SOURCE_DIR}/sil
                                            ${PROJECT_SOURCE_DIR}/hal)
# world.h includes scenario.h, which holds struct fw_params.
target_link_libraries(sil_world PUBLIC PkgConfig::SIL_WORLD_ODE firmware m)
khepera_c11(sil_world)

# Not a test: prints the cost of a step and of a sensor read (make bench).
add_executable(world_bench world_bench.c)
target_link_libraries(world_bench PRIVATE sil_world sil_scenario)
khepera_c11(world_bench)
