-- A version-3 universe to version 4: version 4 added only SQLite's snapshot table, so on PostgreSQL
-- only the version changes.
COMMENT ON TABLE source IS 'foonkb schema version 4';
