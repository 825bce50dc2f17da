-- The highest id of each table whose rows the merge numbers itself, read under the write lock.
SELECT (SELECT coalesce(max(id), 0) FROM object_label), (SELECT coalesce(max(id), 0) FROM state_label),
       (SELECT coalesce(max(id), 0) FROM motion_label), (SELECT coalesce(max(id), 0) FROM state),
       (SELECT coalesce(max(id), 0) FROM object_node), (SELECT coalesce(max(id), 0) FROM functional_unit);
