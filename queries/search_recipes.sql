-- Recipe names match with '_' and '-' read as spaces ("peanut butter" finds peanut_butter_and_jelly).
SELECT s.id, s.name, (SELECT COUNT(DISTINCT o.unit_id) FROM occurrence o WHERE o.source_id = s.id)
FROM source s WHERE REPLACE(REPLACE(LOWER(s.name), '_', ' '), '-', ' ') LIKE ?1 ESCAPE '\' ORDER BY s.name, s.id;
