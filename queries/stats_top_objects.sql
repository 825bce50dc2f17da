-- Object labels by the number of distinct units that use or make one of their nodes.
SELECT l.label, COUNT(DISTINCT uo.unit_id) AS units
FROM unit_object uo JOIN object_node n ON n.id = uo.object_node_id JOIN object_label l ON l.id = n.object_label_id
GROUP BY l.id ORDER BY units DESC, l.label LIMIT ?1;
