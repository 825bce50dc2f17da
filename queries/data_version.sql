-- Changes when another connection commits: the store then drops its key->id caches.
PRAGMA data_version;
