UPDATE state_label SET foon_id = ?2 WHERE id = ?1 AND foon_id IS NULL;
