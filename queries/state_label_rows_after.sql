-- The labels above a known id, for the merge's cache (also whether each has its dataset id).
SELECT id, label, foon_id IS NOT NULL FROM state_label WHERE id > ?1;
