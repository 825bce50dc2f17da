SELECT id, label, foon_id FROM state_label;
