SELECT id, label, foon_id FROM object_label;
