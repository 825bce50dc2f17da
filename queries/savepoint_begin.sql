SAVEPOINT nested;
