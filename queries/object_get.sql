SELECT l.label, l.foon_id FROM object_node n JOIN object_label l ON l.id = n.object_label_id WHERE n.id = ?1;
