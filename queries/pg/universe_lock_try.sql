-- The universe's write lock, held to the end of the transaction (a crashed writer's ends with its
-- connection). One key for the whole universe: merges run one after another, so N concurrent
-- imports give what importing their inputs in turn gives, without deadlocks. Readers take no lock.
SELECT pg_try_advisory_xact_lock(7236024437520721739);
