SELECT id, motion_label_id FROM functional_unit ORDER BY id;
