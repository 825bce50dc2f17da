SELECT unit_id, position, line, start_raw, end_raw, start_seconds, end_seconds
FROM occurrence ORDER BY source_id, position;
