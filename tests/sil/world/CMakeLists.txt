# The physics world's tests (sil/world): drive, sensors, pushing,
# determinism. Scenarios are built in code (world_test_scenario.c).
foreach(part rng drive ir sonar object determinism scene sense faults)
  khepera_test(test_world_${part} test_world_${part}.c world_test_scenario.c
               LIBS sil_world sil_scenario)
  khepera_c11(test_world_${part})
endforeach()
