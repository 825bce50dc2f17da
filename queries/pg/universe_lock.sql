-- queries/pg/universe_lock_try.sql, waiting (up to lock_timeout) when another writer holds it.
SELECT pg_advisory_xact_lock(7236024437520721739);
