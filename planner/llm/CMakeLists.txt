find_package(CURL REQUIRED)
foonkb_layer(foonkb_llm LINK foonkb_core CURL::libcurl)
