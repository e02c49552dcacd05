# The line cameras' tests (sil/camera): colours, geometry, the rig.
# They classify pixels with the segmentation's own classifier (hal_common).
# libOSMesa leaks a little per context (osmesa.lsan.supp says what); the
# suppression covers only allocations made inside libOSMesa.
foreach(part band colours geometry rig)
  khepera_test(test_camera_${part} test_camera_${part}.c camera_test_scene.c
               LIBS sil_camera hal_common)
  khepera_c11(test_camera_${part})
  set_property(TEST test_camera_${part} APPEND PROPERTY ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/osmesa.lsan.supp:print_suppressions=0")
endforeach()
