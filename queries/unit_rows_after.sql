-- The unit keys above a known id, for the merge's cache.
SELECT id, key FROM functional_unit WHERE id > ?1;
