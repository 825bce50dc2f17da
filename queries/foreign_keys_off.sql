-- A bulk merge into an empty database checks references once before commit (foreign_key_check)
-- instead of at every insert. Takes effect only outside a transaction.
PRAGMA foreign_keys = OFF;
