# Fails if a file under DIR includes anything but the firmware's own headers,
# the HAL header and the C library. Run with -DDIR=...
include(${CMAKE_CURRENT_LIST_DIR}/check_includes.cmake)

set(allowed_system assert ctype errno float limits math stdarg stdbool stddef
    stdint stdio stdlib string)
file(GLOB own RELATIVE ${DIR}/interface ${DIR}/interface/*.h)
list(APPEND own hal.h)

function(firmware_include_allowed line allowed_var)
  if(line MATCHES "<([a-z]+)\\.h>")
    list(FIND allowed_system ${CMAKE_MATCH_1} i)
  elseif(line MATCHES "\"([^\"]+)\"")
    list(FIND own ${CMAKE_MATCH_1} i)
  else()
    set(i -1)
  endif()
  if(i EQUAL -1)
    set(${allowed_var} FALSE PARENT_SCOPE)
  else()
    set(${allowed_var} TRUE PARENT_SCOPE)
  endif()
endfunction()

check_includes(${DIR} firmware_include_allowed
               "firmware includes more than hal.h and the C library")
