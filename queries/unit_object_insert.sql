INSERT INTO unit_object (unit_id, role, position, object_node_id, in_motion) VALUES (?1, ?2, ?3, ?4, ?5);
