-- The snapshot is bound as text (the store binds no blobs) and kept as the blob of its bytes.
INSERT INTO universe_snapshot (id, data) VALUES (1, CAST(?1 AS BLOB)) ON CONFLICT (id) DO UPDATE SET data = excluded.data;
