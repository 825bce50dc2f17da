SELECT l.id, l.label, COUNT(DISTINCT uo.unit_id)
FROM object_label l LEFT JOIN object_node n ON n.object_label_id = l.id LEFT JOIN unit_object uo ON uo.object_node_id = n.id
WHERE l.label LIKE ?1 ESCAPE '\' GROUP BY l.id ORDER BY 3 DESC, l.label;
