SELECT state_id, object_label_id FROM state_ingredient;
