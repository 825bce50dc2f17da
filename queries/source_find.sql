SELECT id FROM source WHERE kind = ?1 AND content_hash = ?2;
