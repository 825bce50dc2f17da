# The task planner knows only the model: no store, no graph. The offline search lives in offline/.
foonkb_layer(foonkb_task FOLDERS . offline PUBLIC foonkb_model)

# The input schemas are part of the formats, so they are built in; the
# motion library, the grounding map, the forms table and the object geometry table stay data files that users edit, found through
# default_motion_library_path(), default_grounding_path(), default_forms_path() and default_object_geometry_path().
set(schema_files
  ${PROJECT_SOURCE_DIR}/data/schemas/motion_library.schema.json
  ${PROJECT_SOURCE_DIR}/data/schemas/environment.schema.json
  ${PROJECT_SOURCE_DIR}/data/schemas/targets.schema.json
  ${PROJECT_SOURCE_DIR}/data/schemas/plan.schema.json
  ${PROJECT_SOURCE_DIR}/data/schemas/grounding.schema.json
  ${PROJECT_SOURCE_DIR}/data/schemas/forms.schema.json
  ${PROJECT_SOURCE_DIR}/data/schemas/object_geometry.schema.json)
foonkb_embed_texts(foonkb_task NAMESPACE foonkb::task::schemas COMMENT "Embedding data/schemas/*.schema.json"
  INPUTS ${schema_files})
target_compile_definitions(foonkb_task PRIVATE FOONKB_DATA_DIR_DEFAULT="${PROJECT_SOURCE_DIR}/data")
