-- foonkb knowledge base schema. The whole schema is this file; PRAGMA user_version is its version.
-- Identity: the `key` columns of state and object_node hold the canonical keys computed in
-- src/model/identity.cpp; functional_unit.key spells the same unit identity in row ids (see there).
-- The unique indexes on them make de-duplication exact. Every index that is not a primary key is a
-- named CREATE INDEX, so that a bulk merge into an empty database can build them after the rows
-- (src/store/store.cpp, "deferred indexes"); only source keeps its inline UNIQUE, which every
-- merge needs. Kept close to standard SQL so that the same
-- tables and named queries can move to PostgreSQL (INSERT ... ON CONFLICT works in both).

-- Vocabularies. Object labels also name ingredients and related objects.
-- foon_id: the dataset's numeric O/S/M id, from the first source that gives one (an attribute, never
-- identity); a label first met without one (an ingredient, a related object) gets it later.
CREATE TABLE object_label (
  id      INTEGER PRIMARY KEY,
  label   TEXT NOT NULL,
  foon_id INTEGER
);
CREATE UNIQUE INDEX object_label_by_label ON object_label(label);
CREATE TABLE state_label (
  id      INTEGER PRIMARY KEY,
  label   TEXT NOT NULL,
  foon_id INTEGER
);
CREATE UNIQUE INDEX state_label_by_label ON state_label(label);
CREATE TABLE motion_label (
  id      INTEGER PRIMARY KEY,
  label   TEXT NOT NULL,
  foon_id INTEGER
);
CREATE UNIQUE INDEX motion_label_by_label ON motion_label(label);

-- A full state: label, optional ingredient set, optional related object.
CREATE TABLE state (
  id             INTEGER PRIMARY KEY,
  state_label_id INTEGER NOT NULL REFERENCES state_label(id),
  related_id     INTEGER REFERENCES object_label(id),
  key            TEXT NOT NULL
);
CREATE UNIQUE INDEX state_by_key ON state(key);
CREATE TABLE state_ingredient (
  state_id        INTEGER NOT NULL REFERENCES state(id),
  object_label_id INTEGER NOT NULL REFERENCES object_label(id),
  PRIMARY KEY (state_id, object_label_id)
) WITHOUT ROWID;

-- Object node = object label + set of states. (No reference-level-2 key: goal matching runs on the
-- loaded universe, which derives it from the states.)
CREATE TABLE object_node (
  id              INTEGER PRIMARY KEY,
  object_label_id INTEGER NOT NULL REFERENCES object_label(id),
  key             TEXT NOT NULL
);
CREATE UNIQUE INDEX object_node_by_key ON object_node(key);
CREATE INDEX object_node_by_label ON object_node(object_label_id);
CREATE TABLE object_node_state (
  object_node_id INTEGER NOT NULL REFERENCES object_node(id),
  state_id       INTEGER NOT NULL REFERENCES state(id),
  PRIMARY KEY (object_node_id, state_id)
) WITHOUT ROWID;

-- Functional unit = inputs -> motion -> outputs. key: the motion_label id, then each side as the
-- sorted set of "<in-motion 0|1>:<object_node id>", i.e. unit_key() of identity.h with every object
-- key replaced by its row id (object keys are unique, so the two are equivalent, and this one is short).
-- unit_object keeps each side in the order first seen, without repeats.
CREATE TABLE functional_unit (
  id              INTEGER PRIMARY KEY,
  motion_label_id INTEGER NOT NULL REFERENCES motion_label(id),
  key             TEXT NOT NULL
);
CREATE UNIQUE INDEX functional_unit_by_key ON functional_unit(key);
CREATE TABLE unit_object (
  unit_id        INTEGER NOT NULL REFERENCES functional_unit(id),
  role           TEXT NOT NULL CHECK (role IN ('input', 'output')),
  position       INTEGER NOT NULL,
  object_node_id INTEGER NOT NULL REFERENCES object_node(id),
  in_motion      INTEGER NOT NULL CHECK (in_motion IN (0, 1)),
  PRIMARY KEY (unit_id, role, position)
) WITHOUT ROWID;
-- "Which units make (or use) this object node": the edge list the graph layer walks backwards.
CREATE INDEX unit_object_by_node ON unit_object(object_node_id, role);

-- Provenance. A source is a FOON file, a video or a plan; the same kind and content hash is the
-- same source, so importing it again adds nothing. details: kind-specific JSON (duration, planner...).
CREATE TABLE source (
  id           INTEGER PRIMARY KEY,
  kind         TEXT NOT NULL,
  name         TEXT NOT NULL,
  path         TEXT NOT NULL,
  content_hash TEXT NOT NULL,
  details      TEXT NOT NULL DEFAULT '{}',
  imported_at  TEXT NOT NULL,
  UNIQUE (kind, content_hash)
);
CREATE INDEX source_by_name ON source(name);

-- The recipe's goal: the object node carrying the dish-category tag on its O line.
CREATE TABLE source_goal (
  source_id      INTEGER NOT NULL REFERENCES source(id),
  object_node_id INTEGER NOT NULL REFERENCES object_node(id),
  category_tag   TEXT NOT NULL,
  PRIMARY KEY (source_id, object_node_id)
) WITHOUT ROWID;

-- Each occurrence of a unit in a source: position, line, time span as written and in seconds.
CREATE TABLE occurrence (
  source_id     INTEGER NOT NULL REFERENCES source(id),
  position      INTEGER NOT NULL,
  unit_id       INTEGER NOT NULL REFERENCES functional_unit(id),
  line          INTEGER NOT NULL,
  start_raw     TEXT NOT NULL,
  end_raw       TEXT NOT NULL,
  start_seconds REAL,
  end_seconds   REAL,
  PRIMARY KEY (source_id, position)
) WITHOUT ROWID;
CREATE INDEX occurrence_by_unit ON occurrence(unit_id);

-- The whole universe as the graph layer loads it, in one row (src/store/universe_snapshot.h): every
-- write transaction rewrites it before it commits, so it is never stale; a command's start-up reads
-- it instead of scanning the tables. A universe over the size the store snapshots has no row here.
-- SQLite's only: a PostgreSQL universe is read from its tables.
CREATE TABLE universe_snapshot (
  id   INTEGER PRIMARY KEY CHECK (id = 1),
  data BLOB NOT NULL
);

PRAGMA user_version = 4;
