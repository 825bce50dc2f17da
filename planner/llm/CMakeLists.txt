find_package(CURL REQUIRED)
foonkb_layer(foonkb_llm PUBLIC foonkb_task foonkb_model PRIVATE CURL::libcurl)

# The reply schemas are part of the protocol with the model, so they are built in.
file(GLOB reply_schema_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/schemas/llm_*.schema.json)
foonkb_embed_texts(foonkb_llm NAMESPACE foonkb::llm::schemas COMMENT "Embedding data/schemas/llm_*.schema.json"
  INPUTS ${reply_schema_files})
