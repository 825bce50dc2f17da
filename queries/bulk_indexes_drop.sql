-- The indexes a bulk merge into an empty database builds after the rows (one sort each instead of
-- a random B-tree insert per row); store.cpp recreates whichever of them this removed.
DROP INDEX object_label_by_label;
DROP INDEX state_label_by_label;
DROP INDEX motion_label_by_label;
DROP INDEX state_by_key;
DROP INDEX object_node_by_key;
DROP INDEX object_node_by_label;
DROP INDEX functional_unit_by_key;
DROP INDEX unit_object_by_node;
DROP INDEX source_by_name;
DROP INDEX occurrence_by_unit;
