find_package(CURL REQUIRED)
foonkb_layer(foonkb_llm LINK foonkb_core foonkb_task CURL::libcurl)

# The reply schemas are part of the protocol with the model, so they are built in.
file(GLOB reply_schema_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/schemas/llm_*.schema.json)
set(embedded_reply_schemas ${CMAKE_CURRENT_BINARY_DIR}/embedded_reply_schemas.cpp)
add_custom_command(
  OUTPUT ${embedded_reply_schemas}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${embedded_reply_schemas} -DNAMESPACE=foonkb::llm::schemas
          "-DINPUTS=${reply_schema_files}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${reply_schema_files} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding data/schemas/llm_*.schema.json"
  VERBATIM)
target_sources(foonkb_llm PRIVATE ${embedded_reply_schemas})
