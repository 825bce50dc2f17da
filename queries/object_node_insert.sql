INSERT INTO object_node (object_label_id, key, level2_key) VALUES (?1, ?2, ?3);
