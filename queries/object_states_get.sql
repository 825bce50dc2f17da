SELECT s.id, l.label, l.foon_id, r.label
FROM object_node_state ns JOIN state s ON s.id = ns.state_id
JOIN state_label l ON l.id = s.state_label_id LEFT JOIN object_label r ON r.id = s.related_id
WHERE ns.object_node_id = ?1;
