-- A name imported twice with different content: the newest source wins.
SELECT id, kind, name, path, content_hash, details FROM source WHERE name = ?1 ORDER BY id DESC LIMIT 1;
