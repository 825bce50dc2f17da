SELECT s.id, l.label, l.foon_id, r.label
FROM state s JOIN state_label l ON l.id = s.state_label_id LEFT JOIN object_label r ON r.id = s.related_id;
