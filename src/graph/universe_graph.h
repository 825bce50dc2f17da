// UniverseGraph: the FOON universe as a Boost.Graph bipartite graph. Vertices are object nodes and
// functional units (a kind tells which); edges run object -> unit for a unit's inputs (with the
// in-motion flag) and unit -> object for its outputs. Built once per Universe, with the indexes
// retrieval needs ("units that make this node" are the in-edges of an object vertex), so that a
// query touches only the part of the graph around its goal. Retrieval walks the same adjacency
// through FlatLists: a walk over a large universe is bound by cache misses.
#pragma once

#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <cstdint>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "src/graph/flat_lists.h"
#include "src/model/identity.h"
#include "src/model/universe.h"

namespace foonkb {

enum class VertexKind : uint8_t { Object, Unit };

struct GraphVertex {
  VertexKind kind = VertexKind::Object;
  uint32_t index = 0;  // into Universe::objects or Universe::units, by kind
};

struct GraphEdge {
  bool in_motion = false;
};

// A compressed sparse row graph: built in one pass over the edges with a few allocations (a
// universe of millions of edges stays compact, and loading it is a small part of a command).
using FoonGraph = boost::compressed_sparse_row_graph<boost::bidirectionalS, GraphVertex, GraphEdge, boost::no_property,
                                                     uint32_t, uint32_t>;
using GraphVertexId = FoonGraph::vertex_descriptor;

class UniverseGraph {
 public:
  // Keeps a reference: `universe` must outlive the graph.
  explicit UniverseGraph(const Universe& universe);

  const Universe& universe() const { return universe_; }
  const FoonGraph& graph() const { return graph_; }
  size_t object_count() const { return universe_.objects.size(); }
  size_t unit_count() const { return universe_.units.size(); }

  // Object vertices come first, then unit vertices.
  GraphVertexId object_vertex(size_t object) const { return object; }
  GraphVertexId unit_vertex(size_t unit) const { return object_count() + unit; }

  // Units that have `object` among their outputs (the in-edges of its vertex), in ascending index.
  std::span<const uint32_t> producers(size_t object) const { return producers_.of(object); }
  template <class Visit>
  void for_each_producer(size_t object, Visit visit) const {
    for (uint32_t unit : producers(object)) visit(size_t{unit});
  }
  // A unit's input and output object nodes, in the order of Universe::units[unit].
  std::span<const uint32_t> inputs(size_t unit) const { return inputs_.of(unit); }
  std::span<const uint32_t> outputs(size_t unit) const { return outputs_.of(unit); }
  // Units that have `object` among their inputs (the out-edges of its vertex), in ascending index.
  template <class Visit>
  void for_each_consumer(size_t object, Visit visit) const {
    for (auto [edge, end] = boost::out_edges(object_vertex(object), graph_); edge != end; ++edge)
      visit(size_t{graph_[boost::target(*edge, graph_)].index});
  }

  // Object nodes whose label is `label` (canonical), in ascending index.
  std::span<const uint32_t> objects_labelled(const std::string& label) const;
  // Object nodes that satisfy `goal` (canonical) at `level`, in ascending index.
  std::vector<size_t> matching(const ObjectNode& goal, ReferenceLevel level) const;

 private:
  const Universe& universe_;
  FoonGraph graph_;
  FlatLists producers_, inputs_, outputs_;
  std::unordered_map<std::string, std::vector<uint32_t>> by_label_;
};

}  // namespace foonkb
