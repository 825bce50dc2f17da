INSERT INTO functional_unit (motion_label_id, key) VALUES (?1, ?2) RETURNING id;
