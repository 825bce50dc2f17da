# foonkb_embed_texts(<target> NAMESPACE <ns> COMMENT <text> INPUTS <files...>)
# Adds to <target> a generated source holding each input file's text (cmake/EmbedText.cmake),
# read through <ns>::embedded_texts(): SQL, schemas and other protocol text built into the binary.
function(foonkb_embed_texts target)
  cmake_parse_arguments(PARSE_ARGV 1 EMBED "" "NAMESPACE;COMMENT" "INPUTS")
  string(REPLACE "::" "_" stem "${EMBED_NAMESPACE}")
  set(output ${CMAKE_CURRENT_BINARY_DIR}/embedded_${stem}.cpp)
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${output} -DNAMESPACE=${EMBED_NAMESPACE}
            "-DINPUTS=${EMBED_INPUTS}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
    DEPENDS ${EMBED_INPUTS} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
    COMMENT "${EMBED_COMMENT}"
    VERBATIM)
  target_sources(${target} PRIVATE ${output})
endfunction()
