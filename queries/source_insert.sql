INSERT INTO source (kind, name, path, content_hash, details, imported_at)
VALUES (?1, ?2, ?3, ?4, ?5, strftime('%Y-%m-%dT%H:%M:%SZ', 'now'));
