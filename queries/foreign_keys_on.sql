-- Every write transaction except a bulk merge checks references at every insert.
PRAGMA foreign_keys = ON;
