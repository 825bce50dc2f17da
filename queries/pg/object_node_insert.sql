INSERT INTO object_node (object_label_id, key) VALUES (?1, ?2) RETURNING id;
