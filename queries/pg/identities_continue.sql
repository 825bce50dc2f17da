-- After rows were inserted with their ids (foonkb db copy): each identity column continues after
-- the highest id, as SQLite's INTEGER PRIMARY KEY does.
SELECT setval(pg_get_serial_sequence('object_label', 'id'), coalesce(max(id), 0) + 1, false) FROM object_label;
SELECT setval(pg_get_serial_sequence('state_label', 'id'), coalesce(max(id), 0) + 1, false) FROM state_label;
SELECT setval(pg_get_serial_sequence('motion_label', 'id'), coalesce(max(id), 0) + 1, false) FROM motion_label;
SELECT setval(pg_get_serial_sequence('state', 'id'), coalesce(max(id), 0) + 1, false) FROM state;
SELECT setval(pg_get_serial_sequence('object_node', 'id'), coalesce(max(id), 0) + 1, false) FROM object_node;
SELECT setval(pg_get_serial_sequence('functional_unit', 'id'), coalesce(max(id), 0) + 1, false) FROM functional_unit;
SELECT setval(pg_get_serial_sequence('source', 'id'), coalesce(max(id), 0) + 1, false) FROM source;
