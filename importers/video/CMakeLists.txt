find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TESSERACT REQUIRED IMPORTED_TARGET tesseract)
foonkb_layer(foonkb_video LINK foonkb_core ${OpenCV_LIBS} PkgConfig::TESSERACT)
if(TARGET foonkb_video)
  target_include_directories(foonkb_video SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
  # data/lexicon.json is found through default_lexicon_path().
  target_compile_definitions(foonkb_video PRIVATE FOONKB_DATA_DIR_DEFAULT="${PROJECT_SOURCE_DIR}/data")
endif()
