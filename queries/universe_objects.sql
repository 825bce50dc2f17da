SELECT id, object_label_id FROM object_node ORDER BY id;
