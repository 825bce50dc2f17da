SELECT unit_id, role = 'output', object_node_id, in_motion FROM unit_object ORDER BY unit_id, role, position;
