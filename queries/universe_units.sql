SELECT u.id, m.label FROM functional_unit u JOIN motion_label m ON m.id = u.motion_label_id ORDER BY u.id;
