-- A version-3 universe to version 4 (schema.sql): the snapshot table, empty until the next write
-- transaction fills it; the tables it snapshots are as version 3 left them.
CREATE TABLE universe_snapshot (
  id   INTEGER PRIMARY KEY CHECK (id = 1),
  data BLOB NOT NULL
);
PRAGMA user_version = 4;
