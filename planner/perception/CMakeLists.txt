# Target object nodes from the scenes' text (lexicon) or from a vision LLM; it reads the scenes
# in their scenes.json form, not through the video importer.
foonkb_layer(foonkb_perception PUBLIC foonkb_task foonkb_llm foonkb_model)
# data/schemas/llm_targets.schema.json is found through default_llm_targets_schema_path().
target_compile_definitions(foonkb_perception PRIVATE FOONKB_DATA_DIR_DEFAULT="${PROJECT_SOURCE_DIR}/data")
