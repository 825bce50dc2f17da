SELECT id FROM state WHERE key = ?1;
