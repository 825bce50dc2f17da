SELECT s.name, o.position, o.line, o.start_raw, o.end_raw, o.start_seconds, o.end_seconds
FROM occurrence o JOIN source s ON s.id = o.source_id WHERE o.unit_id = ?1 ORDER BY s.name, o.position;
