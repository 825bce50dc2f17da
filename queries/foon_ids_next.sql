SELECT (SELECT coalesce(max(foon_id) + 1, 0) FROM object_label),
       (SELECT coalesce(max(foon_id) + 1, 0) FROM state_label),
       (SELECT coalesce(max(foon_id) + 1, 0) FROM motion_label);
