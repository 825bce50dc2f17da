-- Object nodes whose object label matches, with the units that use or make each.
SELECT n.id, n.key, COUNT(DISTINCT uo.unit_id)
FROM object_node n JOIN object_label l ON l.id = n.object_label_id LEFT JOIN unit_object uo ON uo.object_node_id = n.id
WHERE l.label LIKE ?1 ESCAPE '\' GROUP BY n.id ORDER BY 3 DESC, n.key;
