SELECT role, object_node_id, in_motion FROM unit_object WHERE unit_id = ?1 ORDER BY role, position;
