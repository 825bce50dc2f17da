SELECT id, state_label_id, related_id, key FROM state;
