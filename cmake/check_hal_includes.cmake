# Fails if a file under DIR (hal/) includes a firmware header (any name in
# FIRMWARE, firmware/interface) or a simulator one (any header under SIL,
# sil/, by name or by its path there, and the simulator's libraries: LCM,
# ODE, OpenGL/OSMesa, libyaml, libpng). The HAL serves the firmware and the
# simulator serves the HAL, never the other way round (docs/architecture.md).
# Run with -DDIR=... -DFIRMWARE=... -DSIL=...
include(${CMAKE_CURRENT_LIST_DIR}/check_includes.cmake)

foreach(v DIR FIRMWARE SIL)
  if(NOT IS_DIRECTORY "${${v}}")
    message(FATAL_ERROR "${v}='${${v}}' is not a folder")
  endif()
endforeach()
file(GLOB firmware_headers RELATIVE ${FIRMWARE} ${FIRMWARE}/*.h)
file(GLOB_RECURSE sil_paths RELATIVE ${SIL} ${SIL}/*.h)
set(forbidden ${firmware_headers} ${sil_paths})
foreach(p ${sil_paths})
  get_filename_component(n ${p} NAME)
  list(APPEND forbidden ${n})
endforeach()
if(NOT firmware_headers OR NOT sil_paths)
  message(FATAL_ERROR "no headers found under ${FIRMWARE} or ${SIL}: wrong folder?")
endif()

function(hal_include_allowed line allowed_var)
  set(${allowed_var} TRUE PARENT_SCOPE)
  if(line MATCHES "\"([^\"]+)\"")
    set(inc ${CMAKE_MATCH_1})
    get_filename_component(name ${inc} NAME)
    list(FIND forbidden ${inc} i)
    list(FIND forbidden ${name} j)
    if(NOT i EQUAL -1 OR NOT j EQUAL -1 OR inc MATCHES "^(\\.\\./)*(sil|firmware)/")
      set(${allowed_var} FALSE PARENT_SCOPE)
    endif()
  elseif(line MATCHES "<(lcm/|ode/|GL/|yaml\\.h|png\\.h)")
    set(${allowed_var} FALSE PARENT_SCOPE)
  endif()
endfunction()

check_includes(${DIR} hal_include_allowed
               "the HAL includes firmware or simulator headers")
