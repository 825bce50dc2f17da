-- ROLLBACK TO keeps the savepoint open; RELEASE closes it.
ROLLBACK TO nested;
RELEASE nested;
