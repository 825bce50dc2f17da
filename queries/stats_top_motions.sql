SELECT m.label, COUNT(*) AS units FROM functional_unit u JOIN motion_label m ON m.id = u.motion_label_id
GROUP BY m.id ORDER BY units DESC, m.label LIMIT ?1;
