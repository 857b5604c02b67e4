# terradyn_embed(<target> <symbol> <file>): compiles <file>'s text into <target> as
# `extern const char <symbol>[]`, so apps run their default scene without a path to the source tree.
function(terradyn_embed target symbol file)
  set(out "${CMAKE_CURRENT_BINARY_DIR}/${symbol}.cc")
  add_custom_command(
    OUTPUT "${out}"
    COMMAND ${CMAKE_COMMAND} -DIN=${file} -DOUT=${out} -DSYMBOL=${symbol}
            -P ${PROJECT_SOURCE_DIR}/cmake/TerradynEmbedFile.cmake
    DEPENDS "${file}" ${PROJECT_SOURCE_DIR}/cmake/TerradynEmbedFile.cmake
    VERBATIM)
  target_sources(${target} PRIVATE "${out}")
endfunction()
