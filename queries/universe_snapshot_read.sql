SELECT data FROM universe_snapshot WHERE id = 1;
