-- Object labels by the number of distinct units that use or make one of their nodes. Counted label
-- by label through the indexes (object_node_by_label, unit_object_by_node): grouping every edge of
-- the universe by label instead sorts them all first, half again as slow.
WITH counted AS MATERIALIZED (
  SELECT l.label, (SELECT COUNT(DISTINCT uo.unit_id) FROM object_node n JOIN unit_object uo ON uo.object_node_id = n.id
                   WHERE n.object_label_id = l.id) AS units
  FROM object_label l)
SELECT label, units FROM counted WHERE units > 0 ORDER BY units DESC, label LIMIT ?1;
