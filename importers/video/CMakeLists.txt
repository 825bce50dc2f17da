find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TESSERACT REQUIRED IMPORTED_TARGET tesseract)
# The headers expose OpenCV's types and the lexicon; Tesseract stays inside.
foonkb_layer(foonkb_video PUBLIC foonkb_model ${OpenCV_LIBS} PRIVATE PkgConfig::TESSERACT)
target_include_directories(foonkb_video SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
