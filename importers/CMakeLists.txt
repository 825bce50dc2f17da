# FOON text and JSON readers (the model only).
foonkb_layer(foonkb_importers PUBLIC foonkb_model)
# Subtitle files, video frames, OCR, scenes and key-frame grids (OpenCV, Tesseract).
add_subdirectory(video)
