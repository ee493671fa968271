# Runs one spaplan command and checks its exit code and, optionally, the
# first line of stderr (ERR: equal, ERR_REGEX: matches), that stderr or
# stdout contains a string (ERR_HAS, OUT_HAS) or that stdout matches a
# regex (OUT_REGEX). ARGS is a list, or its items joined by "@@" (what
# spaplan_check_cli passes: add_test would split a list at its semicolons).
#   cmake -DEXE=... -DARGS="a@@b" -DEXIT=2 [-DERR=...] [-DERR_REGEX=...] [-DERR_HAS=...]
#         [-DOUT_REGEX=...] [-DOUT_HAS=...] [-DWORKDIR=...] -P check_cli.cmake
string(REPLACE "@@" ";" ARGS "${ARGS}")
if(NOT WORKDIR)
  set(WORKDIR ".")
endif()
execute_process(COMMAND ${EXE} ${ARGS} WORKING_DIRECTORY ${WORKDIR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT "${rc}" STREQUAL "${EXIT}")
  message(FATAL_ERROR "exit code ${rc}, expected ${EXIT}\nstdout:\n${out}\nstderr:\n${err}")
endif()
string(REGEX REPLACE "\n.*" "" first "${err}")
if(DEFINED ERR AND NOT "${first}" STREQUAL "${ERR}")
  message(FATAL_ERROR "first line of stderr:\n  ${first}\nexpected:\n  ${ERR}")
endif()
if(DEFINED ERR_REGEX AND NOT "${first}" MATCHES "${ERR_REGEX}")
  message(FATAL_ERROR "first line of stderr does not match ${ERR_REGEX}:\n  ${first}")
endif()
if(DEFINED OUT_REGEX AND NOT "${out}" MATCHES "${OUT_REGEX}")
  message(FATAL_ERROR "stdout does not match ${OUT_REGEX}:\n${out}")
endif()
foreach(stream ERR OUT)
  if(DEFINED ${stream}_HAS)
    string(TOLOWER ${stream} var)
    string(FIND "${${var}}" "${${stream}_HAS}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "std${var} lacks:\n  ${${stream}_HAS}\nstd${var}:\n${${var}}")
    endif()
  endif()
endforeach()
