-- The canonical keys above a known id, for the merge's cache.
SELECT id, key FROM state WHERE id > ?1;
