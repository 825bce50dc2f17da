INSERT INTO source (kind, name, path, content_hash, details, imported_at)
VALUES (?1, ?2, ?3, ?4, ?5, to_char(now() AT TIME ZONE 'UTC', 'YYYY-MM-DD"T"HH24:MI:SS"Z"')) RETURNING id;
