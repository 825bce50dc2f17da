SELECT unit_id, position, line, start_raw, end_raw, start_seconds, end_seconds
FROM occurrence WHERE source_id = ?1 ORDER BY position;
