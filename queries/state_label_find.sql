SELECT id FROM state_label WHERE label = ?1;
