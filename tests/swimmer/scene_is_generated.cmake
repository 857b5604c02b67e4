# A checked-in scene is its generator's: regenerate it (APP ARGS --write-scene GOT) and compare
# it with WANT byte for byte. ARGS: the generator's options, separated by semicolons.
execute_process(COMMAND ${APP} ${ARGS} --write-scene ${GOT} RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${APP} ${ARGS} --write-scene failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WANT} ${GOT} RESULT_VARIABLE diff)
if(NOT diff EQUAL 0)
  message(FATAL_ERROR "${WANT} differs from the generator's scene ${GOT}; regenerate it with "
                      "${APP} ${ARGS} --write-scene ${WANT}")
endif()
