-- A name imported twice with different content: the newest source wins. ?2: a kind, or '' for any.
SELECT id, kind, name, path, content_hash, details FROM source WHERE name = ?1 AND (?2 = '' OR kind = ?2) ORDER BY id DESC LIMIT 1;
