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

// Collects the document and hands it to the stream in large pieces.
class XmlBuffer {
 public:
  explicit XmlBuffer(std::ostream& out) : out_(out) {}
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
    for (char c : text) switch (c) {
        case '<': text_ += "&lt;"; break;
        case '>': text_ += "&gt;"; break;
        case '&': text_ += "&amp;"; break;
        case '"': text_ += "&quot;"; break;
        case '\'': text_ += "&apos;"; break;
        default: text_ += c;
      }
  }
  void data(std::string_view key, std::string_view value) {
    open_data(key);
    escaped(value);
    close_data();
  }
  void open_data(std::string_view key) { *this << "      <data key=\"" << key << "\">"; }
  void close_data() { *this << "</data>\n"; }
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
    xml << "    <node id=\"n" << object << "\">\n";
    xml.data("key0", tag == tags.end() ? std::string_view() : tag->second);
    xml.open_data("key2");
    write_joined(xml, node, ", ", [](const State& state, auto add) {
      for (const std::string& ingredient : state.ingredients) add(ingredient);
    });
    xml.close_data();
    xml.data("key3", "object");
    xml.data("key5", node.label);
    xml.open_data("key6");
    write_joined(xml, node, ", ", [](const State& state, auto add) {
      if (!state.related.empty()) add(state.related);
    });
    xml.close_data();
    xml.open_data("key7");
    write_joined(xml, node, "; ", [](const State& state, auto add) { add(state_text(state)); });
    xml.close_data();
    xml << "    </node>\n";
  }
  const size_t units_from = universe.objects.size();  // unit vertices follow the object vertices
  for (size_t unit = 0; unit < universe.units.size(); ++unit) {
    xml << "    <node id=\"n" << units_from + unit << "\">\n";
    xml.data("key0", "");
    xml.data("key2", "");
    xml.data("key3", "motion");
    xml.data("key5", universe.units[unit].motion);
    xml.data("key6", "");
    xml.data("key7", "");
    xml << "    </node>\n";
  }
  size_t edge_count = 0;
  auto edge = [&](size_t source, size_t target, bool in_motion, std::string_view kind) {
    xml << "    <edge id=\"e" << edge_count++ << "\" source=\"n" << source << "\" target=\"n" << target << "\">\n";
    xml.data("key1", in_motion ? "1" : "0");
    xml.data("key4", kind);
    xml << "    </edge>\n";
  };
  for (size_t unit = 0; unit < universe.units.size(); ++unit) {
    for (const UnitEdge& input : universe.units[unit].inputs) edge(input.object, units_from + unit, input.in_motion, "input");
    for (const UnitEdge& output : universe.units[unit].outputs)
      edge(units_from + unit, output.object, output.in_motion, "output");
  }
  xml << kFooter;
}

}  // namespace foonkb
