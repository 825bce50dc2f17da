SELECT (SELECT COUNT(*) FROM source), (SELECT COUNT(*) FROM functional_unit), (SELECT COUNT(*) FROM occurrence),
       (SELECT COUNT(*) FROM object_node), (SELECT COUNT(*) FROM object_label), (SELECT COUNT(*) FROM state),
       (SELECT COUNT(*) FROM motion_label);
