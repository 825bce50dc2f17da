#include "src/graph/universe_graph.h"

#include <limits>

#include "src/model/error.h"

namespace foonkb {

UniverseGraph::UniverseGraph(const Universe& universe)
    : universe_(universe), graph_(universe.objects.size() + universe.units.size()) {
  if (boost::num_vertices(graph_) > std::numeric_limits<uint32_t>::max())
    throw Error(ErrorKind::Failed, "the universe is too large for the graph view");
  for (size_t object = 0; object < universe.objects.size(); ++object) {
    graph_[object_vertex(object)] = {VertexKind::Object, static_cast<uint32_t>(object)};
    by_label_[universe.objects[object].label].push_back(static_cast<uint32_t>(object));
  }
  // Units are added in ascending index, so every object's in- and out-edges are in ascending unit order.
  for (size_t unit = 0; unit < universe.units.size(); ++unit) {
    graph_[unit_vertex(unit)] = {VertexKind::Unit, static_cast<uint32_t>(unit)};
    for (const UnitEdge& input : universe.units[unit].inputs)
      boost::add_edge(object_vertex(input.object), unit_vertex(unit), GraphEdge{input.in_motion}, graph_);
    for (const UnitEdge& output : universe.units[unit].outputs)
      boost::add_edge(unit_vertex(unit), object_vertex(output.object), GraphEdge{output.in_motion}, graph_);
  }
  if (boost::num_edges(graph_) > std::numeric_limits<uint32_t>::max())
    throw Error(ErrorKind::Failed, "the universe has too many edges for the graph view");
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
