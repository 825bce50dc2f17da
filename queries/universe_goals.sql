SELECT source_id, object_node_id, category_tag FROM source_goal ORDER BY source_id, object_node_id;
