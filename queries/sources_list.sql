-- Every source with its details, oldest first.
SELECT id, kind, name, path, content_hash, details, imported_at FROM source ORDER BY id;
