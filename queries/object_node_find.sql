SELECT id FROM object_node WHERE key = ?1;
