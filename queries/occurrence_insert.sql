INSERT INTO occurrence (source_id, position, unit_id, line, start_raw, end_raw, start_seconds, end_seconds)
VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8);
