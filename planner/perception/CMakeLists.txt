foonkb_layer(foonkb_perception LINK foonkb_core foonkb_video foonkb_task foonkb_llm)
if(TARGET foonkb_perception)
  # data/schemas/llm_targets.schema.json is found through default_llm_targets_schema_path().
  target_compile_definitions(foonkb_perception PRIVATE FOONKB_DATA_DIR_DEFAULT="${PROJECT_SOURCE_DIR}/data")
endif()
