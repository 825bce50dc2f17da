#include "exporters/graphml_exporter.h"

#include <boost/graph/graphml.hpp>
#include <boost/property_map/function_property_map.hpp>
#include <unordered_map>

#include "src/graph/state_syntax.h"
#include "src/graph/universe_graph.h"
#include "src/model/text.h"

namespace foonkb {
namespace {

using EdgeId = FoonGraph::edge_descriptor;

// The text of one node field of an object vertex; a unit vertex has only kind and label.
template <class Field>
auto object_field(const UniverseGraph& view, Field field) {
  return boost::make_function_property_map<GraphVertexId, std::string>([&view, field](GraphVertexId vertex) {
    const GraphVertex& values = view.graph()[vertex];
    if (values.kind != VertexKind::Object) return std::string();
    return field(view.universe().objects[values.index], values.index);
  });
}

}  // namespace

void write_graphml(std::ostream& out, const Universe& universe) {
  const UniverseGraph view(universe);
  const FoonGraph& graph = view.graph();
  std::unordered_map<size_t, std::string> tags;
  for (const UniverseRecipe& recipe : universe.recipes)
    for (const RecipeGoal& goal : recipe.goals) tags.emplace(goal.object, goal.category_tag);

  boost::dynamic_properties properties;
  properties.property("kind", boost::make_function_property_map<GraphVertexId, std::string>([&](GraphVertexId v) {
    return std::string(graph[v].kind == VertexKind::Object ? "object" : "motion");
  }));
  properties.property("label", boost::make_function_property_map<GraphVertexId, std::string>([&](GraphVertexId v) {
    return graph[v].kind == VertexKind::Object ? universe.objects[graph[v].index].label
                                               : universe.units[graph[v].index].motion;
  }));
  properties.property("states", object_field(view, [](const ObjectNode& node, size_t) {
    std::vector<std::string> states;
    for (const State& state : node.states) states.push_back(state_text(state));
    return join(states, "; ");
  }));
  properties.property("ingredients", object_field(view, [](const ObjectNode& node, size_t) {
    std::vector<std::string> ingredients;
    for (const State& state : node.states) ingredients.insert(ingredients.end(), state.ingredients.begin(), state.ingredients.end());
    return join(ingredients, ", ");
  }));
  properties.property("related", object_field(view, [](const ObjectNode& node, size_t) {
    std::vector<std::string> related;
    for (const State& state : node.states)
      if (!state.related.empty()) related.push_back(state.related);
    return join(related, ", ");
  }));
  properties.property("category_tag", object_field(view, [&tags](const ObjectNode&, size_t object) {
    auto tag = tags.find(object);
    return tag == tags.end() ? std::string() : tag->second;
  }));
  properties.property("kind", boost::make_function_property_map<EdgeId, std::string>([&](EdgeId e) {
    return std::string(graph[boost::source(e, graph)].kind == VertexKind::Object ? "input" : "output");
  }));
  properties.property("in_motion",
                      boost::make_function_property_map<EdgeId, bool>([&](EdgeId e) { return graph[e].in_motion; }));
  boost::write_graphml(out, graph, boost::get(boost::vertex_index, graph), properties, true);
}

}  // namespace foonkb
