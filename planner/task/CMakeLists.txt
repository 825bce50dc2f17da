foonkb_layer(foonkb_task LINK foonkb_core)

# The input schemas are part of the formats, so they are built in (embedded_schemas.cpp); the
# motion library stays a data file that users edit, found through default_motion_library_path().
set(schema_files
  ${PROJECT_SOURCE_DIR}/data/schemas/motion_library.schema.json
  ${PROJECT_SOURCE_DIR}/data/schemas/environment.schema.json
  ${PROJECT_SOURCE_DIR}/data/schemas/targets.schema.json
  ${PROJECT_SOURCE_DIR}/data/schemas/plan.schema.json)
set(embedded_schemas ${CMAKE_CURRENT_BINARY_DIR}/embedded_schemas.cpp)
add_custom_command(
  OUTPUT ${embedded_schemas}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${embedded_schemas} -DNAMESPACE=foonkb::task::schemas
          "-DINPUTS=${schema_files}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${schema_files} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding data/schemas/*.schema.json"
  VERBATIM)
if(TARGET foonkb_task)
  target_sources(foonkb_task PRIVATE ${embedded_schemas})
  target_compile_definitions(foonkb_task PRIVATE FOONKB_DATA_DIR_DEFAULT="${PROJECT_SOURCE_DIR}/data")
endif()
