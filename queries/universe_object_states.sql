SELECT object_node_id, state_id FROM object_node_state;
