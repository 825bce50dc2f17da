INSERT INTO source_goal (source_id, object_node_id, category_tag) VALUES (?1, ?2, ?3)
ON CONFLICT DO NOTHING;
