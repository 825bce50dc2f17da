SELECT object_node_id, category_tag FROM source_goal WHERE source_id = ?1;
