-- PostgreSQL has no PRAGMA user_version: the version is the comment on table source
-- (queries/pg/schema.sql); 0 when there is no such table or comment. Read from the catalog tables
-- with the statement's snapshot (not through to_regclass, whose catalog cache may predate the
-- commit of a schema another process created while this one waited for the lock).
SELECT coalesce((SELECT substring(d.description FROM 'foonkb schema version ([0-9]+)')::bigint
                 FROM pg_description d JOIN pg_class c ON c.oid = d.objoid
                 WHERE d.classoid = 'pg_class'::regclass AND d.objsubid = 0
                   AND c.relname = 'source' AND c.relnamespace = current_schema()::regnamespace), 0);
