# check_includes(DIR RULE WHAT): the scan the include checks share
# (check_firmware_includes.cmake, check_hal_includes.cmake). Every #include
# line of DIR's .c and .h files, subfolders too, goes to the function named
# RULE, called as RULE(LINE ALLOWED_VAR), which sets ALLOWED_VAR in its
# caller to TRUE or FALSE. The check fails with "WHAT:" and every line
# refused, or when DIR has no #include line at all (a wrong folder would
# otherwise pass).
function(check_includes dir rule what)
  file(GLOB_RECURSE files ${dir}/*.c ${dir}/*.h)
  set(bad "")
  set(count 0)
  foreach(f ${files})
    file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include")
    foreach(l ${lines})
      math(EXPR count "${count} + 1")
      cmake_language(CALL ${rule} "${l}" allowed)
      if(NOT allowed)
        string(APPEND bad "\n  ${f}: ${l}")
      endif()
    endforeach()
  endforeach()
  if(count EQUAL 0)
    message(FATAL_ERROR "no #include lines found under ${dir}: wrong folder?")
  endif()
  if(bad)
    message(FATAL_ERROR "${what}:${bad}")
  endif()
endfunction()
