INSERT INTO state_ingredient (state_id, object_label_id) VALUES (?1, ?2);
