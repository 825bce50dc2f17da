INSERT INTO state (state_label_id, related_id, key) VALUES (?1, ?2, ?3) RETURNING id;
