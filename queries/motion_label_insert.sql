-- The id is the merge's own (Store::Impl::KeyTable, under the write lock).
INSERT INTO motion_label (id, label, foon_id) VALUES (?1, ?2, ?3);
