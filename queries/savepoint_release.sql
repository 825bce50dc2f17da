RELEASE nested;
