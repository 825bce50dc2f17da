SELECT id, label, foon_id FROM motion_label;
