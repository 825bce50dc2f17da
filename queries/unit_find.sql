SELECT id FROM functional_unit WHERE key = ?1;
