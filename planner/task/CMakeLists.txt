foonkb_layer(foonkb_task LINK foonkb_core)

# The input schemas are part of the formats, so they are built in; the
# motion library, the grounding map and the forms table stay data files that users edit, found through
# default_motion_library_path(), default_grounding_path() and default_forms_path().
set(schema_files
  ${PROJECT_SOURCE_DIR}/data/schemas/motion_library.schema.json
  ${PROJECT_SOURCE_DIR}/data/schemas/environment.schema.json
  ${PROJECT_SOURCE_DIR}/data/schemas/targets.schema.json
  ${PROJECT_SOURCE_DIR}/data/schemas/plan.schema.json
  ${PROJECT_SOURCE_DIR}/data/schemas/grounding.schema.json
  ${PROJECT_SOURCE_DIR}/data/schemas/forms.schema.json)
if(TARGET foonkb_task)
  foonkb_embed_texts(foonkb_task NAMESPACE foonkb::task::schemas COMMENT "Embedding data/schemas/*.schema.json"
    INPUTS ${schema_files})
  target_compile_definitions(foonkb_task PRIVATE FOONKB_DATA_DIR_DEFAULT="${PROJECT_SOURCE_DIR}/data")
endif()

# The offline planner's parts, one job a file (planner/task/offline/).
if(TARGET foonkb_task)
  file(GLOB offline_planner_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/offline/*.cpp)
  target_sources(foonkb_task PRIVATE ${offline_planner_sources})
endif()
