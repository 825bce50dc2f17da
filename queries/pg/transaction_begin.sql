-- Writers are serialized by queries/pg/universe_lock.sql, so each statement of a write transaction
-- reads everything committed before the lock was granted.
BEGIN ISOLATION LEVEL READ COMMITTED;
