#include "exporters/graphml_exporter.h"

#include <charconv>
#include <unordered_map>

#include "src/graph/state_syntax.h"

namespace foonkb {
namespace {

// The layout boost::write_graphml gives these keys over the UniverseGraph (keys sorted by name,
// vertices in index order, edges unit by unit; boost::read_graphml reads it), written directly from
// the universe: boost's writer formats every value through a string stream, most of the time of a
// whole-universe export.
constexpr std::string_view kHeader =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    "<graphml xmlns=\"http://graphml.graphdrawing.org/xmlns\" "
    "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
    "xsi:schemaLocation=\"http://graphml.graphdrawing.org/xmlns "
    "http://graphml.graphdrawing.org/xmlns/1.0/graphml.xsd\">\n"
    "  <key id=\"key0\" for=\"node\" attr.name=\"category_tag\" attr.type=\"string\" />\n"
    "  <key id=\"key1\" for=\"edge\" attr.name=\"in_motion\" attr.type=\"boolean\" />\n"
    "  <key id=\"key2\" for=\"node\" attr.name=\"ingredients\" attr.type=\"string\" />\n"
    "  <key id=\"key3\" for=\"node\" attr.name=\"kind\" attr.type=\"string\" />\n"
    "  <key id=\"key4\" for=\"edge\" attr.name=\"kind\" attr.type=\"string\" />\n"
    "  <key id=\"key5\" for=\"node\" attr.name=\"label\" attr.type=\"string\" />\n"
    "  <key id=\"key6\" for=\"node\" attr.name=\"related\" attr.type=\"string\" />\n"
    "  <key id=\"key7\" for=\"node\" attr.name=\"states\" attr.type=\"string\" />\n"
    "  <graph id=\"G\" edgedefault=\"directed\" parse.nodeids=\"canonical\" parse.edgeids=\"canonical\" "
    "parse.order=\"nodesfirst\">\n";
constexpr std::string_view kFooter = "  </graph>\n</graphml>\n";

std::string_view entity(char c) {
  switch (c) {
    case '<': return "&lt;";
    case '>': return "&gt;";
    case '&': return "&amp;";
    case '"': return "&quot;";
    case '\'': return "&apos;";
    default: return {};
  }
}

// Collects the document and hands it to the stream in large pieces.
class XmlBuffer {
 public:
  explicit XmlBuffer(std::ostream& out) : out_(out) { text_.reserve(kFlushSize + (kFlushSize >> 2)); }
  ~XmlBuffer() { flush(); }
  XmlBuffer& operator<<(std::string_view text) {
    text_ += text;
    if (text_.size() > kFlushSize) flush();
    return *this;
  }
  XmlBuffer& operator<<(size_t number) {
    char digits[24];
    text_.append(digits, std::to_chars(digits, digits + sizeof digits, number).ptr);
    return *this;
  }
  // Character data with XML's five entities; a text of spaces only keeps its first as &#32; (as
  // Boost.PropertyTree encodes it, so that it reads back).
  void escaped(std::string_view text) {
    if (!text.empty() && text.find_first_not_of(' ') == std::string_view::npos) {
      text_ += "&#32;";
      text_.append(text.size() - 1, ' ');
      return;
    }
    while (!text.empty()) {  // runs of plain characters appended whole
      size_t plain = 0;
      while (plain < text.size() && entity(text[plain]).empty()) ++plain;
      text_.append(text.substr(0, plain));
      if (plain == text.size()) return;
      text_ += entity(text[plain]);
      text.remove_prefix(plain + 1);
    }
  }
  void flush() {
    out_.write(text_.data(), static_cast<std::streamsize>(text_.size()));
    text_.clear();
  }

 private:
  static constexpr size_t kFlushSize = 1 << 16;
  std::ostream& out_;
  std::string text_;
};

// Writes the parts `part` gives of every state of `node`, `separator` between them, as escaped text.
template <class Part>
void write_joined(XmlBuffer& xml, const ObjectNode& node, std::string_view separator, Part part) {
  bool first = true;
  for (const State& state : node.states) part(state, [&](std::string_view item) {
      if (!first) xml << separator;
      first = false;
      xml.escaped(item);
    });
}

}  // namespace

void write_graphml(std::ostream& out, const Universe& universe) {
  std::unordered_map<size_t, std::string_view> tags;
  for (const UniverseRecipe& recipe : universe.recipes)
    for (const RecipeGoal& goal : recipe.goals) tags.emplace(goal.object, goal.category_tag);

  XmlBuffer xml(out);
  xml << kHeader;
  for (size_t object = 0; object < universe.objects.size(); ++object) {
    const ObjectNode& node = universe.objects[object];
    auto tag = tags.find(object);
    xml << "    <node id=\"n" << object << "\">\n      <data key=\"key0\">";
    xml.escaped(tag == tags.end() ? std::string_view() : tag->second);
    xml << "</data>\n      <data key=\"key2\">";
    write_joined(xml, node, ", ", [](const State& state, auto add) {
      for (const std::string& ingredient : state.ingredients) add(ingredient);
    });
    xml << "</data>\n      <data key=\"key3\">object</data>\n      <data key=\"key5\">";
    xml.escaped(node.label);
    xml << "</data>\n      <data key=\"key6\">";
    write_joined(xml, node, ", ", [](const State& state, auto add) {
      if (!state.related.empty()) add(state.related);
    });
    xml << "</data>\n      <data key=\"key7\">";
    write_joined(xml, node, "; ", [](const State& state, auto add) { add(state_text(state)); });
    xml << "</data>\n    </node>\n";
  }
  const size_t units_from = universe.objects.size();  // unit vertices follow the object vertices
  for (size_t unit = 0; unit < universe.units.size(); ++unit) {
    xml << "    <node id=\"n" << units_from + unit
        << "\">\n      <data key=\"key0\"></data>\n      <data key=\"key2\"></data>\n"
           "      <data key=\"key3\">motion</data>\n      <data key=\"key5\">";
    xml.escaped(universe.units[unit].motion);
    xml << "</data>\n      <data key=\"key6\"></data>\n      <data key=\"key7\"></data>\n    </node>\n";
  }
  size_t edge_count = 0;
  auto edge = [&](size_t source, size_t target, bool in_motion, std::string_view kind) {
    xml << "    <edge id=\"e" << edge_count++ << "\" source=\"n" << source << "\" target=\"n" << target
        << (in_motion ? "\">\n      <data key=\"key1\">1</data>\n      <data key=\"key4\">"
                      : "\">\n      <data key=\"key1\">0</data>\n      <data key=\"key4\">")
        << kind << "</data>\n    </edge>\n";
  };
  for (size_t unit = 0; unit < universe.units.size(); ++unit) {
    for (const UnitEdge& input : universe.units[unit].inputs) edge(input.object, units_from + unit, input.in_motion, "input");
    for (const UnitEdge& output : universe.units[unit].outputs)
      edge(units_from + unit, output.object, output.in_motion, "output");
  }
  xml << kFooter;
}

}  // namespace foonkb
