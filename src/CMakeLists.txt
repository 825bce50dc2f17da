# The core, three layers: model values and identity (with the text helpers and the lexicon),
# the store (SQLite, PostgreSQL), the Boost.Graph view. Store and graph know only the model.
foonkb_layer(foonkb_model FOLDERS model PUBLIC nlohmann_json::nlohmann_json)
foonkb_precompile_headers(foonkb_model)  # the other layers reuse it (cmake/FoonkbLayer.cmake)
# data/lexicon.json is found through default_lexicon_path(). On that file only: the layers reuse the
# model's precompiled header, which must not be built with a definition they lack.
set_source_files_properties(model/lexicon.cpp PROPERTIES COMPILE_DEFINITIONS FOONKB_DATA_DIR_DEFAULT="${PROJECT_SOURCE_DIR}/data")

foonkb_layer(foonkb_store FOLDERS store PUBLIC foonkb_model foonkb_sqlite PRIVATE foonkb_libpq_headers)
file(GLOB query_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/queries/*.sql)
foonkb_embed_texts(foonkb_store NAMESPACE foonkb::sql COMMENT "Embedding schema.sql and queries/*.sql"
  INPUTS ${PROJECT_SOURCE_DIR}/schema.sql ${query_files})
# PostgreSQL's variants of those (same name) where the dialect differs, and its own few statements.
file(GLOB pg_query_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/queries/pg/*.sql)
foonkb_embed_texts(foonkb_store NAMESPACE foonkb::sql_pg COMMENT "Embedding queries/pg/*.sql" INPUTS ${pg_query_files})

# Boost.Graph's adjacency list is header-only: the graph layer loads no Boost library.
foonkb_layer(foonkb_graph FOLDERS graph PUBLIC foonkb_model Boost::headers)
