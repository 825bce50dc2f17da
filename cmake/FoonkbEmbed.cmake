# foonkb_embed_texts(<target> NAMESPACE <ns> COMMENT <text> INPUTS <files...>)
# Adds to <target> the generated header "embedded/<ns as a path>.h" (foonkb::sql ->
# "embedded/foonkb/sql.h") and its source (cmake/EmbedText.cmake): one foonkb::EmbeddedText
# constant per input file, <ns>::<file name without extensions>. SQL, schemas and other protocol
# text built into the binary.
function(foonkb_embed_texts target)
  cmake_parse_arguments(PARSE_ARGV 1 EMBED "" "NAMESPACE;COMMENT" "INPUTS")
  string(REPLACE "::" "/" path "${EMBED_NAMESPACE}")
  set(generated ${PROJECT_BINARY_DIR}/generated)
  set(header ${generated}/embedded/${path}.h)
  set(source ${generated}/embedded/${path}.cpp)
  add_custom_command(
    OUTPUT ${header} ${source}
    COMMAND ${CMAKE_COMMAND} -DHEADER=${header} -DINCLUDE=embedded/${path}.h -DSOURCE=${source} -DNAMESPACE=${EMBED_NAMESPACE}
            -DROOT=${PROJECT_SOURCE_DIR} "-DINPUTS=${EMBED_INPUTS}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
    DEPENDS ${EMBED_INPUTS} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
    COMMENT "${EMBED_COMMENT}"
    VERBATIM)
  target_sources(${target} PRIVATE ${header} ${source})
  target_include_directories(${target} PUBLIC ${generated})
endfunction()
