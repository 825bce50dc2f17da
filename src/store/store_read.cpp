// The small per-id reads behind recipe, unit, object, stats and search (the dense universe load
// is universe_read.cpp).
#include <algorithm>
#include <unordered_map>

#include "src/model/error.h"
#include "src/model/identity.h"
#include "src/store/store.h"
#include "src/store/row_reading.h"
#include "src/store/store_impl.h"

namespace foonkb {
namespace {

// Reads one object node, unit or recipe at a time, remembering the objects it has read.
class Reader {
 public:
  explicit Reader(Store::Impl& impl) : impl_(impl) {}

  std::optional<ObjectNode> object(int64_t id) {
    if (auto found = objects_.find(id); found != objects_.end()) return found->second;
    std::optional<ObjectNode> node;
    impl_.statement(sql::object_get).start().bind(1, id).rows([&](const db::Statement& row) {
      node = ObjectNode{row.text(0), {}, foon_id_of(row, 1)};
    });
    if (!node) return std::nullopt;
    std::vector<int64_t> state_ids;
    impl_.statement(sql::object_states_get).start().bind(1, id).rows([&](const db::Statement& row) {
      state_ids.push_back(row.integer(0));
      node->states.push_back(state_from_row(row));
    });
    for (size_t i = 0; i < state_ids.size(); ++i)
      impl_.statement(sql::state_ingredients_get).start().bind(1, state_ids[i]).rows([&](const db::Statement& row) {
        node->states[i].ingredients.push_back(row.text(0));
      });
    canonicalize(*node);
    objects_.emplace(id, *node);
    return node;
  }

  std::optional<StoredUnit> unit(int64_t id) {
    std::optional<StoredUnit> stored;
    impl_.statement(sql::unit_get).start().bind(1, id).rows([&](const db::Statement& row) {
      stored = StoredUnit{id};
      stored->unit.motion = row.text(0);
      stored->unit.motion_foon_id = foon_id_of(row, 1);
    });
    if (!stored) return std::nullopt;
    std::vector<std::tuple<bool, int64_t, bool>> edges;  // output?, object id, in motion
    impl_.statement(sql::unit_objects_get).start().bind(1, id).rows([&](const db::Statement& row) {
      edges.emplace_back(row.text(0) == "output", row.integer(1), row.integer(2) != 0);
    });
    for (const auto& [output, object_id, in_motion] : edges) {
      UnitObject taking_part{*object(object_id), in_motion};
      (output ? stored->unit.outputs : stored->unit.inputs).push_back(std::move(taking_part));
      (output ? stored->output_ids : stored->input_ids).push_back(object_id);
    }
    return stored;
  }

 private:
  Store::Impl& impl_;
  std::unordered_map<int64_t, ObjectNode> objects_;
};

UnitSpan span_from_row(const db::Statement& row, int first) {  // position, line, raw x2, seconds x2
  UnitSpan span;
  span.position = static_cast<int>(row.integer(first));
  span.line = static_cast<int>(row.integer(first + 1));
  span.start_raw = row.text(first + 2);
  span.end_raw = row.text(first + 3);
  if (!row.is_null(first + 4)) span.start_seconds = row.real(first + 4);
  if (!row.is_null(first + 5)) span.end_seconds = row.real(first + 5);
  return span;
}

// LIKE pattern for a case-insensitive substring search, '\' escaping the wildcards.
std::string like_pattern(std::string_view text) {
  std::string pattern = "%";
  for (char c : normalize_label(text)) {
    if (c == '%' || c == '_' || c == '\\') pattern += '\\';
    pattern += c;
  }
  return pattern + "%";
}

SourceRecord source_from_row(const db::Statement& row) {
  return SourceRecord{row.integer(0), Source{row.text(1), row.text(2), row.text(3), row.text(4), row.text(5)}, row.text(6)};
}

}  // namespace

std::optional<Recipe> Store::recipe(std::string_view name, std::string_view kind) {
  Impl& impl = *impl_;
  return impl.read_snapshot([&]() -> std::optional<Recipe> {
    std::optional<Recipe> recipe;
    int64_t source_id = 0;
    impl.statement(sql::source_by_name).start().bind(1, name).bind(2, kind).rows([&](const db::Statement& row) {
      source_id = row.integer(0);
      recipe = Recipe{Source{row.text(1), row.text(2), row.text(3), row.text(4), row.text(5)}};
    });
    if (!recipe) return std::nullopt;
    std::vector<std::pair<int64_t, std::string>> goals;  // object id, category tag
    impl.statement(sql::source_goals).start().bind(1, source_id).rows([&](const db::Statement& row) {
      goals.emplace_back(row.integer(0), row.text(1));
    });
    std::vector<std::pair<int64_t, UnitSpan>> occurrences;
    impl.statement(sql::source_occurrences).start().bind(1, source_id).rows([&](const db::Statement& row) {
      occurrences.emplace_back(row.integer(0), span_from_row(row, 1));
    });
    Reader reader(impl);
    std::vector<StoredUnit> units;
    for (auto& [unit_id, span] : occurrences) {
      units.push_back(*reader.unit(unit_id));
      recipe->units.push_back(UnitOccurrence{units.back().unit, std::move(span)});
    }
    // The tag goes back where a FOON file writes it: on the goal as an output (as an input only
    // when the recipe never makes it).
    for (const auto& [object_id, tag] : goals) {
      bool tagged = false;
      for (size_t u = 0; u < units.size(); ++u)
        for (size_t i = 0; i < units[u].output_ids.size(); ++i)
          if (units[u].output_ids[i] == object_id) recipe->units[u].unit.outputs[i].category_tag = tag, tagged = true;
      for (size_t u = 0; u < units.size() && !tagged; ++u)
        for (size_t i = 0; i < units[u].input_ids.size(); ++i)
          if (units[u].input_ids[i] == object_id) recipe->units[u].unit.inputs[i].category_tag = tag;
    }
    return recipe;
  });
}

std::vector<SourceRecord> Store::sources() {
  Impl& impl = *impl_;
  return impl.read_snapshot([&] {
    std::vector<SourceRecord> sources;
    impl.statement(sql::sources_list).rows([&](const db::Statement& row) { sources.push_back(source_from_row(row)); });
    return sources;
  });
}

std::vector<SourceRecord> Store::sources(std::string_view name) {
  Impl& impl = *impl_;
  return impl.read_snapshot([&] {
    std::vector<SourceRecord> sources;
    impl.statement(sql::sources_named).start().bind(1, name).rows([&](const db::Statement& row) {
      sources.push_back(source_from_row(row));
    });
    return sources;
  });
}

std::optional<StoredUnit> Store::unit(int64_t id) {
  Impl& impl = *impl_;
  return impl.read_snapshot([&] {
    std::optional<StoredUnit> stored = Reader(impl).unit(id);
    if (stored)
      impl.statement(sql::unit_occurrences_get).start().bind(1, id).rows([&](const db::Statement& row) {
        stored->occurrences.emplace_back(row.text(0), span_from_row(row, 1));
      });
    return stored;
  });
}

std::optional<StoredObject> Store::object(int64_t id) {
  Impl& impl = *impl_;
  return impl.read_snapshot([&]() -> std::optional<StoredObject> {
    std::optional<ObjectNode> node = Reader(impl).object(id);
    if (!node) return std::nullopt;
    StoredObject stored{id, std::move(*node)};
    impl.statement(sql::object_units_get).start().bind(1, id).rows([&](const db::Statement& row) {
      (row.text(1) == "output" ? stored.made_by : stored.used_by).push_back(row.integer(0));
    });
    return stored;
  });
}

StoreStats Store::stats(size_t top) {
  Impl& impl = *impl_;
  return impl.read_snapshot([&] {
    StoreStats stats;
    impl.statement(sql::stats_counts).rows([&](const db::Statement& row) {
      size_t* fields[] = {&stats.recipes, &stats.units, &stats.occurrences, &stats.object_nodes,
                          &stats.objects, &stats.states, &stats.motions};
      for (int i = 0; i < 7; ++i) *fields[i] = static_cast<size_t>(row.integer(i));
    });
    auto top_list = [&](const EmbeddedText& query, std::vector<LabelCount>& out) {
      impl.statement(query).start().bind(1, static_cast<int64_t>(top)).rows([&](const db::Statement& row) {
        out.push_back(LabelCount{row.text(0), static_cast<size_t>(row.integer(1))});
      });
    };
    top_list(sql::stats_top_objects, stats.top_objects);
    top_list(sql::stats_top_motions, stats.top_motions);
    return stats;
  });
}

std::vector<RecipeSummary> Store::recipes() {
  Impl& impl = *impl_;
  return impl.read_snapshot([&] {
    std::vector<RecipeSummary> recipes;
    DenseIndex index;
    impl.statement(sql::recipes_list).rows([&](const db::Statement& row) {
      index.add(row.integer(0), recipes.size());
      recipes.push_back(RecipeSummary{row.integer(0), row.text(1), row.text(2), row.text(3),
                                      static_cast<size_t>(row.integer(4))});
    });
    std::vector<std::pair<size_t, int64_t>> goal_ids;  // recipe index, object node id
    impl.statement(sql::recipes_goals).rows([&](const db::Statement& row) {
      recipes[index[row.integer(0)]].goals.push_back(row.text(1));
      goal_ids.emplace_back(index[row.integer(0)], row.integer(2));
    });
    std::sort(goal_ids.begin(), goal_ids.end());
    Reader reader(impl);
    for (const auto& [recipe, id] : goal_ids) recipes[recipe].goal_nodes.push_back(*reader.object(id));
    return recipes;
  });
}

NextFoonIds Store::next_foon_ids() {
  Impl& impl = *impl_;
  return impl.read_snapshot([&] {
    NextFoonIds next;
    impl.statement(sql::foon_ids_next).rows([&](const db::Statement& row) {
      next = NextFoonIds{static_cast<int>(row.integer(0)), static_cast<int>(row.integer(1)), static_cast<int>(row.integer(2))};
    });
    return next;
  });
}

std::unordered_map<int64_t, UnitSpan> Store::first_spans() {
  Impl& impl = *impl_;
  return impl.read_snapshot([&] {
    std::unordered_map<int64_t, UnitSpan> spans;
    impl.statement(sql::unit_spans_all).rows([&](const db::Statement& row) { spans.emplace(row.integer(0), span_from_row(row, 1)); });
    return spans;
  });
}

std::vector<SearchHit> Store::search(std::string_view text) {
  Impl& impl = *impl_;
  return impl.read_snapshot([&] {
    std::vector<SearchHit> hits;
    std::string name_text(text);  // recipe names are read with '_' and '-' as spaces
    for (char& c : name_text)
      if (c == '_' || c == '-') c = ' ';
    const std::string pattern = like_pattern(text), name_pattern = like_pattern(name_text);
    for (auto [kind, query] : {std::pair{"recipe", &sql::search_recipes}, {"object", &sql::search_objects},
                               {"state", &sql::search_states}, {"motion", &sql::search_motions}})
      impl.statement(*query).start().bind(1, kind == std::string_view("recipe") ? name_pattern : pattern).rows([&](const db::Statement& row) {
        hits.push_back(SearchHit{kind, row.integer(0), row.text(1), static_cast<size_t>(row.integer(2))});
      });
    return hits;
  });
}

}  // namespace foonkb
