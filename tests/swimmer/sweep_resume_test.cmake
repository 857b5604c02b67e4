# cmake -DAPP=terradyn_swimmer -DWORK=folder -P sweep_resume_test.cmake
# A frequency sweep in one thread; the same as a subset first, then resumed in two threads: the
# tables must be identical byte for byte, the resumed run must skip the row it has, and a resume
# with other settings must be refused.
file(REMOVE_RECURSE "${WORK}")
set(common --timestep 0.001 --element-size 0.01 --startup 0.25 --cycles 0.5)
execute_process(COMMAND "${APP}" --mode frequency ${common} --frequencies 1,2 --threads 1
                        --out "${WORK}/one" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "full sweep failed: ${rc}")
endif()
execute_process(COMMAND "${APP}" --mode frequency ${common} --frequencies 2 --threads 2
                        --out "${WORK}/two" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "partial sweep failed: ${rc}")
endif()
execute_process(COMMAND "${APP}" --mode frequency ${common} --frequencies 1,2 --threads 2
                        --out "${WORK}/two" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "resumed sweep failed: ${rc}")
endif()
if(NOT out MATCHES "1 runs \\(1 rows kept")
  message(FATAL_ERROR "the resumed sweep did not skip the row it had:\n${out}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK}/one/speed_vs_frequency.csv"
                        "${WORK}/two/speed_vs_frequency.csv" RESULT_VARIABLE diff)
if(NOT diff EQUAL 0)
  message(FATAL_ERROR "speed_vs_frequency.csv differs between the one-thread and resumed runs")
endif()
execute_process(COMMAND "${APP}" --mode frequency ${common} --frequencies 1 --amplitude 0.15
                        --out "${WORK}/two" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "other settings")
  message(FATAL_ERROR "a resume with other settings was not refused: ${rc} ${err}")
endif()
