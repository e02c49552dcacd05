# The physics world's tests (sil/world): drive, sensors, pushing,
# determinism. Scenarios are built in code (world_test_scenario.c).
foreach(part rng drive ir sonar object determinism scene sense faults)
  khepera_test(test_world_${part} test_world_${part}.c world_test_scenario.c
               LIBS sil_world sil_scenario)
  khepera_c11(test_world_${part})
endforeach()

# The drive and pushing checks again at 25 ms, a coarser step a scenario
# may choose (sim.physics_step_s; docs/performance.md measured it on exp3
# and exp4): the step must not change what a robot or the pushed object
# does (docs/physics.md).
foreach(part drive object)
  khepera_test(test_world_${part}_25ms test_world_${part}.c world_test_scenario.c
               LIBS sil_world sil_scenario)
  khepera_c11(test_world_${part}_25ms)
  target_compile_definitions(test_world_${part}_25ms PRIVATE WTS_DT=0.025)
endforeach()
