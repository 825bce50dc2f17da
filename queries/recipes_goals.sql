SELECT g.source_id, n.key, g.object_node_id FROM source_goal g JOIN object_node n ON n.id = g.object_node_id
ORDER BY g.source_id, n.key;
