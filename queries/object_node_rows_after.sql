-- The canonical keys above a known id, for the merge's cache.
SELECT id, key FROM object_node WHERE id > ?1;
