# Code shared by every HAL implementation: the line camera's segmentation.
add_library(hal_common STATIC blob.c)
target_include_directories(hal_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
khepera_c99(hal_common)
target_link_libraries(hal_common PRIVATE m)
# Runs on the soft-float robot too: each float-to-double promotion is
# written out, as in the firmware.
target_compile_options(hal_common PRIVATE -Wdouble-promotion)
