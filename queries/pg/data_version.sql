-- Changes when another connection commits a merge (every write adds a source, and source ids only
-- grow): the store then drops its key->id caches.
SELECT coalesce(max(id), 0) FROM source;
