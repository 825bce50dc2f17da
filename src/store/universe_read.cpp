// The dense universe load for the graph layer: the snapshot (universe_snapshot.h) when SQLite has
// one, else one scan per table, no joins and no per-row queries. Labels are read once per label
// table and copied from there; the store writes only canonical values, so the load puts states in
// canonical order by their stored key instead of canonicalizing every node again.
#include <algorithm>
#include <numeric>

#include "src/store/row_reading.h"
#include "src/store/store.h"
#include "src/store/store_impl.h"
#include "src/store/universe_snapshot.h"

namespace foonkb {
namespace {

struct Label {
  std::string text;
  int foon_id = -1;
};

// One label table (object, state or motion labels) by row id.
class LabelTable {
 public:
  LabelTable(Store::Impl& impl, const EmbeddedText& query, bool has_foon_id) {
    impl.statement(query).rows([&](const db::Statement& row) {
      index_.add(row.integer(0), labels_.size());
      labels_.push_back(Label{row.text(1), has_foon_id ? foon_id_of(row, 2) : -1});
    });
  }
  const Label& operator[](int64_t id) const { return labels_[index_[id]]; }

 private:
  DenseIndex index_;
  std::vector<Label> labels_;
};

struct StoredState {
  State state;
  std::string key;  // state_key(state): the canonical order of an object node's states
};

std::vector<StoredState> read_states(Store::Impl& impl, const LabelTable& object_labels, DenseIndex& index) {
  const LabelTable state_labels(impl, sql::universe_state_labels, true);
  std::vector<StoredState> states;
  impl.statement(sql::universe_states).rows([&](const db::Statement& row) {
    index.add(row.integer(0), states.size());
    const Label& label = state_labels[row.integer(1)];
    StoredState stored{State{label.text, {}, row.is_null(2) ? std::string() : object_labels[row.integer(2)].text,
                             label.foon_id},
                       row.text(3)};
    states.push_back(std::move(stored));
  });
  impl.statement(sql::universe_state_ingredients).rows([&](const db::Statement& row) {
    states[index[row.integer(0)]].state.ingredients.push_back(object_labels[row.integer(1)].text);
  });
  for (StoredState& stored : states) std::sort(stored.state.ingredients.begin(), stored.state.ingredients.end());
  return states;
}

void read_objects(Store::Impl& impl, const LabelTable& object_labels, Universe& universe, DenseIndex& index) {
  impl.statement(sql::universe_objects).rows([&](const db::Statement& row) {
    index.add(row.integer(0), universe.objects.size());
    universe.object_ids.push_back(row.integer(0));
    const Label& label = object_labels[row.integer(1)];
    universe.objects.push_back(ObjectNode{label.text, {}, label.foon_id});
  });
  DenseIndex state_index;
  const std::vector<StoredState> states = read_states(impl, object_labels, state_index);
  // Each state's rank in canonical (key) order, so that a node's states sort by integers.
  std::vector<uint32_t> by_key(states.size()), rank(states.size());
  std::iota(by_key.begin(), by_key.end(), 0u);
  std::sort(by_key.begin(), by_key.end(), [&](uint32_t a, uint32_t b) { return states[a].key < states[b].key; });
  for (uint32_t position = 0; position < by_key.size(); ++position) rank[by_key[position]] = position;
  std::vector<std::pair<uint32_t, uint32_t>> object_states;  // object index, state rank
  impl.statement(sql::universe_object_states).rows([&](const db::Statement& row) {
    object_states.emplace_back(static_cast<uint32_t>(index[row.integer(0)]),
                               rank[state_index[row.integer(1)]]);
  });
  std::sort(object_states.begin(), object_states.end());
  for (size_t first = 0, last = 0; first < object_states.size(); first = last) {
    while (last < object_states.size() && object_states[last].first == object_states[first].first) ++last;
    std::vector<State>& node_states = universe.objects[object_states[first].first].states;
    node_states.reserve(last - first);
    for (size_t i = first; i < last; ++i) node_states.push_back(states[by_key[object_states[i].second]].state);
  }
}

void read_units(Store::Impl& impl, const DenseIndex& object_index, Universe& universe, DenseIndex& index) {
  const LabelTable motion_labels(impl, sql::universe_motion_labels, true);
  impl.statement(sql::universe_units).rows([&](const db::Statement& row) {
    index.add(row.integer(0), universe.units.size());
    const Label& motion = motion_labels[row.integer(1)];
    universe.units.push_back(UniverseUnit{row.integer(0), motion.text, {}, {}, motion.foon_id});
  });
  impl.statement(sql::universe_unit_objects).rows([&](const db::Statement& row) {
    UniverseUnit& unit = universe.units[index[row.integer(0)]];
    (row.integer(1) != 0 ? unit.outputs : unit.inputs).push_back(UnitEdge{object_index[row.integer(2)], row.integer(3) != 0});
  });
}

void read_recipes(Store::Impl& impl, const DenseIndex& object_index, const DenseIndex& unit_index, Universe& universe) {
  DenseIndex index;
  impl.statement(sql::universe_sources).rows([&](const db::Statement& row) {
    index.add(row.integer(0), universe.recipes.size());
    universe.recipes.push_back(UniverseRecipe{row.integer(0), row.text(1), row.text(2)});
  });
  impl.statement(sql::universe_occurrences).rows([&](const db::Statement& row) {
    universe.recipes[index[row.integer(0)]].units.push_back(unit_index[row.integer(1)]);
  });
  impl.statement(sql::universe_goals).rows([&](const db::Statement& row) {
    universe.recipes[index[row.integer(0)]].goals.push_back(RecipeGoal{object_index[row.integer(1)], row.text(2)});
  });
}

Universe universe_from_tables(Store::Impl& impl) {
  Universe universe;
  DenseIndex object_index, unit_index;
  {
    const LabelTable object_labels(impl, sql::universe_object_labels, true);
    read_objects(impl, object_labels, universe, object_index);
  }
  read_units(impl, object_index, universe, unit_index);
  read_recipes(impl, object_index, unit_index, universe);
  return universe;
}

// Object nodes plus units. On the corpus (5,200) rewriting the snapshot adds some 15 ms to a write
// transaction; a universe this large would add a second or more to every merge, and its reads
// are not a start-up's.
constexpr int64_t kLargestSnapshot = 50'000;

}  // namespace

void refresh_universe_snapshot(Store::Impl& impl) {
  if (impl.statement(sql::universe_size).find_integer().value_or(0) > kLargestSnapshot) {
    impl.statement(sql::universe_snapshot_clear).run();
    return;
  }
  const std::string encoded = encode_universe(universe_from_tables(impl));
  impl.statement(sql::universe_snapshot_write).start().bind(1, encoded).run();
}

Universe Store::universe() {
  Impl& impl = *impl_;
  return impl.read_snapshot([&] {
    if (!impl.postgresql()) {
      std::optional<Universe> snapshot;
      impl.statement(sql::universe_snapshot_read).rows([&](const db::Statement& row) { snapshot = decode_universe(row.text(0)); });
      if (snapshot) return std::move(*snapshot);
    }
    return universe_from_tables(impl);
  });
}

}  // namespace foonkb
