-- Units that use (role input) or make (role output) an object node.
SELECT DISTINCT unit_id, role FROM unit_object WHERE object_node_id = ?1 ORDER BY role, unit_id;
