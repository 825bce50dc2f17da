SELECT sl.id, sl.label, COUNT(DISTINCT uo.unit_id)
FROM state_label sl JOIN state s ON s.state_label_id = sl.id LEFT JOIN object_node_state ns ON ns.state_id = s.id
LEFT JOIN unit_object uo ON uo.object_node_id = ns.object_node_id
WHERE sl.label LIKE ?1 ESCAPE '\' GROUP BY sl.id ORDER BY 3 DESC, sl.label;
