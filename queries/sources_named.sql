-- The sources of one recipe name with their details, oldest first.
SELECT id, kind, name, path, content_hash, details, imported_at FROM source WHERE name = ?1 ORDER BY id;
