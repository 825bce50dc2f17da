SELECT COUNT(*) FROM object_node;
