INSERT INTO state_label (label, foon_id) VALUES (?1, ?2) RETURNING id;
