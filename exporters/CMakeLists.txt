# DOT, GraphML, FOON text and JSON writers.
foonkb_layer(foonkb_exporters LINK foonkb_core)
