# Target object nodes from the scenes' text (lexicon) or from a vision LLM; it reads the scenes
# in their scenes.json form, not through the video importer.
foonkb_layer(foonkb_perception PUBLIC foonkb_task foonkb_llm foonkb_model)
