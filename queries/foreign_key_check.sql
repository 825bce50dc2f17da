-- The rows whose references have no parent: table, rowid, parent table, constraint index.
PRAGMA foreign_key_check;
