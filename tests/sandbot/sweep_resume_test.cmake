# cmake -DAPP=terradyn_sandbot -DWORK=folder -P sweep_resume_test.cmake
# One sweep in one thread; the same sweep as a subset first, then resumed in two threads. The two
# tables must be identical byte for byte, and the resumed run must skip the rows it already has.
file(REMOVE_RECURSE "${WORK}")
set(common --startup 1 --periods 1 --trace_periods 1 --trace_phi 0.6 --omega 10,20)
execute_process(COMMAND "${APP}" --sweep ${common} --phi 0.58,0.633 --threads 1
                        --out "${WORK}/one" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "full sweep failed: ${rc}")
endif()
execute_process(COMMAND "${APP}" --sweep ${common} --phi 0.633 --threads 2
                        --out "${WORK}/two" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "partial sweep failed: ${rc}")
endif()
execute_process(COMMAND "${APP}" --sweep ${common} --phi 0.58,0.633 --threads 2
                        --out "${WORK}/two" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "resumed sweep failed: ${rc}")
endif()
if(NOT out MATCHES "\\(2 rows already in")
  message(FATAL_ERROR "the resumed sweep did not skip the 2 rows it had:\n${out}")
endif()
foreach(f speed_vs_omega.csv speed_trace.csv)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK}/one/${f}" "${WORK}/two/${f}"
                  RESULT_VARIABLE diff)
  if(NOT diff EQUAL 0)
    message(FATAL_ERROR "${f} differs between the one-thread run and the resumed run")
  endif()
endforeach()
# Other settings with an existing table: refused, not mixed.
execute_process(COMMAND "${APP}" --sweep ${common} --phi 0.58 --duty 0.4 --out "${WORK}/two"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "other settings")
  message(FATAL_ERROR "a resume with other settings was not refused: ${rc} ${err}")
endif()
