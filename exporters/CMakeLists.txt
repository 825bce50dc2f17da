# DOT, GraphML, FOON text and JSON writers: model values in, the graph view inside.
foonkb_layer(foonkb_exporters PUBLIC foonkb_model PRIVATE foonkb_graph)
