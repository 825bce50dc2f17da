SELECT s.id, s.kind, s.name, s.path, (SELECT COUNT(*) FROM occurrence o WHERE o.source_id = s.id)
FROM source s ORDER BY s.name, s.id;
