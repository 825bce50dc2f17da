foonkb_layer(foonkb_task LINK foonkb_core)
