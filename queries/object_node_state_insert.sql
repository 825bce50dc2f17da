INSERT INTO object_node_state (object_node_id, state_id) VALUES (?1, ?2);
