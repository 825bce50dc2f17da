# FOON text and JSON readers (core dependencies only).
foonkb_layer(foonkb_importers LINK foonkb_core)
# Subtitle files, video frames, OCR, scenes and key-frame grids (OpenCV, Tesseract).
add_subdirectory(video)
