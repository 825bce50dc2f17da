SELECT source_id, unit_id FROM occurrence ORDER BY source_id, position;
