SELECT id, label FROM motion_label;
