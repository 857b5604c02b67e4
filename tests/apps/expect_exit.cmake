# Runs CMD (arguments separated by '|') and fails unless it exits with status STATUS and its
# stderr matches the regular expression WANT and holds exactly one "error:" line.
#   cmake -DCMD="app|--key|value" -DSTATUS=2 -DWANT="regex" -P expect_exit.cmake
string(REPLACE "|" ";" command "${CMD}")
execute_process(COMMAND ${command} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status STREQUAL "${STATUS}")
  message(FATAL_ERROR "exit status ${status}, expected ${STATUS}\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT err MATCHES "${WANT}")
  message(FATAL_ERROR "stderr does not match '${WANT}':\n${err}")
endif()
string(REGEX MATCHALL "error:" errors "${err}")
list(LENGTH errors count)
if(NOT count EQUAL 1)
  message(FATAL_ERROR "${count} error lines, expected one:\n${err}")
endif()
message(STATUS "exit status ${status}: ${err}")
