SELECT m.label, m.foon_id FROM functional_unit u JOIN motion_label m ON m.id = u.motion_label_id WHERE u.id = ?1;
