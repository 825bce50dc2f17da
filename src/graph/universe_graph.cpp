#include "src/graph/universe_graph.h"

#include <limits>

#include "src/model/error.h"

namespace foonkb {

UniverseGraph::UniverseGraph(const Universe& universe) : universe_(universe) {
  const size_t vertices = universe.objects.size() + universe.units.size();
  size_t edge_count = 0;
  for (const UniverseUnit& unit : universe.units) edge_count += unit.inputs.size() + unit.outputs.size();
  if (vertices > std::numeric_limits<uint32_t>::max() || edge_count > std::numeric_limits<uint32_t>::max())
    throw Error(ErrorKind::Failed, "the universe is too large for the graph view");
  // Edges in unit order, inputs before outputs: the rows of one source keep this order, so every
  // object's in- and out-edges come in ascending unit order.
  std::vector<std::pair<uint32_t, uint32_t>> edges;
  std::vector<GraphEdge> edge_values;
  edges.reserve(edge_count);
  edge_values.reserve(edge_count);
  for (size_t unit = 0; unit < universe.units.size(); ++unit) {
    for (const UnitEdge& input : universe.units[unit].inputs) {
      edges.emplace_back(object_vertex(input.object), unit_vertex(unit));
      edge_values.push_back(GraphEdge{input.in_motion});
    }
    for (const UnitEdge& output : universe.units[unit].outputs) {
      edges.emplace_back(unit_vertex(unit), object_vertex(output.object));
      edge_values.push_back(GraphEdge{output.in_motion});
    }
  }
  graph_ = FoonGraph(boost::edges_are_unsorted_multi_pass, edges.begin(), edges.end(), edge_values.begin(),
                     static_cast<uint32_t>(vertices));
  for (size_t object = 0; object < universe.objects.size(); ++object) {
    graph_[object_vertex(object)] = {VertexKind::Object, static_cast<uint32_t>(object)};
    by_label_[universe.objects[object].label].push_back(static_cast<uint32_t>(object));
  }
  for (size_t unit = 0; unit < universe.units.size(); ++unit)
    graph_[unit_vertex(unit)] = {VertexKind::Unit, static_cast<uint32_t>(unit)};
  for (size_t object = 0; object < universe.objects.size(); ++object) {
    for (auto [edge, end] = boost::in_edges(object_vertex(object), graph_); edge != end; ++edge)
      producers_.items.push_back(graph_[boost::source(*edge, graph_)].index);
    producers_.close_list();
  }
  for (const UniverseUnit& unit : universe.units) {
    for (const UnitEdge& input : unit.inputs) inputs_.items.push_back(static_cast<uint32_t>(input.object));
    inputs_.close_list();
    for (const UnitEdge& output : unit.outputs) outputs_.items.push_back(static_cast<uint32_t>(output.object));
    outputs_.close_list();
  }
}

std::span<const uint32_t> UniverseGraph::objects_labelled(const std::string& label) const {
  auto found = by_label_.find(label);
  if (found == by_label_.end()) return {};
  return found->second;
}

std::vector<size_t> UniverseGraph::matching(const ObjectNode& goal, ReferenceLevel level) const {
  std::vector<size_t> result;
  for (uint32_t object : objects_labelled(goal.label))
    if (satisfies(universe_.objects[object], goal, level)) result.push_back(object);
  return result;
}

}  // namespace foonkb
