SELECT s.id, s.name, (SELECT COUNT(DISTINCT o.unit_id) FROM occurrence o WHERE o.source_id = s.id)
FROM source s WHERE s.name LIKE ?1 ESCAPE '\' ORDER BY s.name, s.id;
