# scenes/swimmer.xml is the generator's default scene: regenerate it and compare byte for byte.
execute_process(COMMAND ${APP} --write-scene ${GOT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "terradyn_swimmer --write-scene failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WANT} ${GOT} RESULT_VARIABLE diff)
if(NOT diff EQUAL 0)
  message(FATAL_ERROR "${WANT} differs from the generator's scene ${GOT}; regenerate it with "
                      "terradyn_swimmer --write-scene scenes/swimmer.xml")
endif()
