-- Run on every connection before anything else: integrity, concurrency, bulk-merge speed.
-- temp_store FILE: a bulk merge's index builds sort beyond the cache in temporary files, not in
-- memory (x1000: 1.3 GiB peak instead of 1.5 GiB, at the same speed).
PRAGMA foreign_keys = ON;
PRAGMA journal_mode = WAL;
PRAGMA synchronous = NORMAL;
PRAGMA cache_size = -262144;
PRAGMA temp_store = FILE;
-- Reads map the file instead of copying every page into the cache: a read command's start-up.
PRAGMA mmap_size = 268435456;
