# Fails, naming the files, if a C file under the source tree's firmware/,
# hal/, sil/, app/ or tests/ is not formatted as .clang-format says.
# Run with -DCLANG_FORMAT=... -DROOT=... (the source tree).
set(files "")
foreach(dir firmware hal sil app tests)
  file(GLOB_RECURSE found ${ROOT}/${dir}/*.c ${ROOT}/${dir}/*.h)
  list(APPEND files ${found})
endforeach()
list(LENGTH files count)
if(count EQUAL 0)
  message(FATAL_ERROR "no C files found under ${ROOT}: wrong folder?")
endif()
list(SORT files)
# One run over all files (one per file is slow); each unformatted spot is
# reported as "FILE:LINE:COL: error: code should be clang-formatted".
execute_process(COMMAND ${CLANG_FORMAT} --style=file --dry-run --Werror ${files}
                WORKING_DIRECTORY ${ROOT} RESULT_VARIABLE rc
                OUTPUT_QUIET ERROR_VARIABLE diagnostics)
set(bad "")
if(NOT rc EQUAL 0)
  string(REGEX MATCHALL "[^\n]+:[0-9]+:[0-9]+: (error|warning)" spots "${diagnostics}")
  set(names "")
  foreach(spot ${spots})
    string(REGEX REPLACE ":[0-9]+:[0-9]+: (error|warning)$" "" f "${spot}")
    file(RELATIVE_PATH rel ${ROOT} ${f})
    list(APPEND names ${rel})
  endforeach()
  list(REMOVE_DUPLICATES names)
  foreach(n ${names})
    string(APPEND bad "\n  ${n}")
  endforeach()
  if(NOT bad)
    message(FATAL_ERROR "${CLANG_FORMAT} failed (${rc}):\n${diagnostics}")
  endif()
endif()
if(bad)
  message(FATAL_ERROR "not formatted as .clang-format says (fix with "
                      "`clang-format -i FILE`):${bad}")
endif()
message(STATUS "${count} C files follow .clang-format")
