SELECT l.label FROM state_ingredient i JOIN object_label l ON l.id = i.object_label_id WHERE i.state_id = ?1;
