SELECT id FROM motion_label WHERE label = ?1;
