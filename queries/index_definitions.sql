-- The explicit indexes (not primary keys or inline UNIQUE) and the statements that create them.
SELECT name, sql FROM sqlite_schema WHERE type = 'index' AND sql IS NOT NULL;
