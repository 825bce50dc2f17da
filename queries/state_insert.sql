-- The id is the merge's own (Store::Impl::KeyTable, under the write lock).
INSERT INTO state (id, state_label_id, related_id, key) VALUES (?1, ?2, ?3, ?4);
