# The core library: model values and identity, the SQLite store, the Boost.Graph view.
file(GLOB core_sources CONFIGURE_DEPENDS model/*.cpp store/*.cpp graph/*.cpp)
add_library(foonkb_core STATIC ${core_sources})
target_link_libraries(foonkb_core
  PUBLIC SQLite::SQLite3 nlohmann_json::nlohmann_json Boost::graph
  PRIVATE foonkb_warnings)
foonkb_precompile_headers(foonkb_core)  # the layers reuse it (cmake/FoonkbLayer.cmake)
target_link_libraries(foonkb_layers INTERFACE foonkb_core)

file(GLOB query_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/queries/*.sql)
foonkb_embed_texts(foonkb_core NAMESPACE foonkb::sql COMMENT "Embedding schema.sql and queries/*.sql"
  INPUTS ${PROJECT_SOURCE_DIR}/schema.sql ${query_files})
