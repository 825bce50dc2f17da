-- One consistent snapshot for a read, whatever writers commit meanwhile.
BEGIN ISOLATION LEVEL REPEATABLE READ, READ ONLY;
