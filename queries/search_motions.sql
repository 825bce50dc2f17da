SELECT m.id, m.label, COUNT(u.id)
FROM motion_label m LEFT JOIN functional_unit u ON u.motion_label_id = m.id
WHERE m.label LIKE ?1 ESCAPE '\' GROUP BY m.id ORDER BY 3 DESC, m.label;
