-- The id is the merge's own (Store::Impl::KeyTable, under the write lock).
INSERT INTO functional_unit (id, motion_label_id, key) VALUES (?1, ?2, ?3);
