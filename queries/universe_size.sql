-- Object nodes plus functional units (ids are dense): whether the universe is small enough to snapshot.
SELECT (SELECT coalesce(max(id), 0) FROM object_node) + (SELECT coalesce(max(id), 0) FROM functional_unit);
