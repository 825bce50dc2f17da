SELECT id FROM object_label WHERE label = ?1;
