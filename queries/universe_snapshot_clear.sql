DELETE FROM universe_snapshot;
