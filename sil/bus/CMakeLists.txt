# The sensor bus: LCM message types generated at build time from sil/lcm/,
# the simulator-to-robot link and the simulator's HAL (docs/lcm.md).
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
find_program(LCM_GEN lcm-gen REQUIRED)

# Every sil/lcm/NAME.lcm holds one type whose C name is NAME (package
# "khepera" + struct "sensors_t" = khepera_sensors_t), so lcm-gen writes
# NAME.c and NAME.h. The generated C stays in the build folder.
set(LCM_TYPES_DIR ${PROJECT_SOURCE_DIR}/sil/lcm)
set(LCM_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/lcmtypes)
file(GLOB LCM_TYPE_FILES CONFIGURE_DEPENDS ${LCM_TYPES_DIR}/*.lcm)
file(MAKE_DIRECTORY ${LCM_GEN_DIR})
set(LCM_GEN_SOURCES "")
foreach(type_file ${LCM_TYPE_FILES})
  get_filename_component(type_name ${type_file} NAME_WE)
  add_custom_command(
    OUTPUT ${LCM_GEN_DIR}/${type_name}.c ${LCM_GEN_DIR}/${type_name}.h
    COMMAND ${LCM_GEN} -c --c-cpath ${LCM_GEN_DIR} --c-hpath ${LCM_GEN_DIR}
            ${type_file}
    DEPENDS ${type_file}
    COMMENT "lcm-gen -c ${type_name}.lcm"
    VERBATIM)
  list(APPEND LCM_GEN_SOURCES ${LCM_GEN_DIR}/${type_name}.c)
endforeach()

# The generated types alone, for anything that reads the messages (the bus,
# tests that decode an LCM log).
add_library(sil_lcm_types STATIC ${LCM_GEN_SOURCES})
target_include_directories(sil_lcm_types PUBLIC ${LCM_GEN_DIR})
target_link_libraries(sil_lcm_types PUBLIC PkgConfig::LCM)
khepera_c11(sil_lcm_types)
# lcm-gen's C mixes int and size_t freely; it is generated, not ours to
# fix, so only it builds without -Wconversion.
target_compile_options(sil_lcm_types PRIVATE -Wno-conversion)
# LCM's coretypes copy a zero-length array as memcpy(NULL, src, 0) (a frame
# without an image has rgb_len 0): harmless, but UBSan's nonnull check
# aborts on it. Only the generated code is exempt, only from that check.
if(KHEPERA_SANITIZE)
  target_compile_options(sil_lcm_types PRIVATE -fno-sanitize=nonnull-attribute)
endif()

add_library(sil_bus STATIC sensor_bus.c sensor_msg.c sim_hal.c)
target_include_directories(sil_bus PUBLIC ${PROJECT_SOURCE_DIR}/sil
                                          ${PROJECT_SOURCE_DIR}/hal
                                   PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sil_bus PUBLIC sil_lcm_types hal_common PkgConfig::LCM m)
khepera_c11(sil_bus)

# Not a test: prints microseconds per published + delivered message.
add_executable(bus_bench bus_bench.c)
target_include_directories(bus_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bus_bench PRIVATE sil_bus)
khepera_c11(bus_bench)
