SELECT n.id, l.label, l.foon_id FROM object_node n JOIN object_label l ON l.id = n.object_label_id ORDER BY n.id;
