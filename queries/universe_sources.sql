SELECT id, kind, name FROM source ORDER BY id;
