#include "exporters/viewer_page.h"

#include <cctype>
#include <string_view>

#include "src/graph/state_syntax.h"
#include "src/model/error.h"

#ifdef FOONKB_VIEWER_BUILT
#include "embedded/foonkb/viewer.h"
#endif

namespace foonkb {
namespace {

#ifdef FOONKB_VIEWER_BUILT
// Text inside a <script> element ends at the first "</"; JSON allows "\/" for "/", so escaping the
// slash keeps both the page and the JSON intact.
std::string script_safe_json(const nlohmann::json& data) {
  const std::string json = data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(json.size());
  for (size_t i = 0; i < json.size(); ++i) {
    out += json[i];
    if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/') out += '\\';
  }
  return out;
}

// The viewer's script as the body of a <script> element: "</script" inside a string or regular
// expression of the bundle would end the element, and "<\/" means the same there.
std::string script_safe_code(std::string_view code) {
  std::string out;
  out.reserve(code.size());
  for (size_t i = 0; i < code.size(); ++i) {
    out += code[i];
    if (code[i] == '<' && i + 1 < code.size() && code[i + 1] == '/' && i + 8 <= code.size()) {
      std::string tag(code.substr(i + 2, 6));
      for (char& c : tag) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (tag == "script") out += '\\';
    }
  }
  return out;
}

std::string html_text(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}
#endif

[[noreturn]] void bad_input(const std::string& file, const std::string& path, const std::string& message) {
  throw Error(ErrorKind::BadInput, message, Location{.file = file, .field = path});
}

// Whether `value` is an array of `count` numbers.
bool numbers(const nlohmann::json& value, size_t count) {
  if (!value.is_array() || value.size() != count) return false;
  for (const nlohmann::json& number : value)
    if (!number.is_number()) return false;
  return true;
}

nlohmann::json side_json(const std::vector<UnitEdge>& edges) {
  nlohmann::json side = nlohmann::json::array();
  for (const UnitEdge& edge : edges) side.push_back({{"object", edge.object}, {"in_motion", edge.in_motion}});
  return side;
}

}  // namespace

void require_viewer_built() {
#ifndef FOONKB_VIEWER_BUILT
  throw Error(ErrorKind::NotBuilt,
              "the browser viewer was not built: run npm ci in exporters/viewer (scripts/setup does), then configure "
              "and build again");
#endif
}

nlohmann::json viewer_graph_json(const Universe& universe, bool neighbourhoods) {
  std::vector<bool> goal(universe.objects.size(), false);
  for (const UniverseRecipe& recipe : universe.recipes)
    for (const RecipeGoal& recipe_goal : recipe.goals) goal[recipe_goal.object] = true;
  nlohmann::json objects = nlohmann::json::array();
  for (size_t i = 0; i < universe.objects.size(); ++i) {
    const ObjectNode& node = universe.objects[i];
    nlohmann::json states = nlohmann::json::array();
    for (const State& state : node.states) states.push_back(state_text(state));
    objects.push_back({{"label", node.label}, {"states", std::move(states)}, {"goal", goal[i]}});
  }
  nlohmann::json units = nlohmann::json::array();
  for (const UniverseUnit& unit : universe.units)
    units.push_back({{"motion", unit.motion}, {"inputs", side_json(unit.inputs)}, {"outputs", side_json(unit.outputs)}});
  return {{"neighbourhoods", neighbourhoods}, {"objects", std::move(objects)}, {"units", std::move(units)}};
}

nlohmann::json viewer_plan_json(nlohmann::json document, const std::string& file) {
  if (!document.is_object() || !document.contains("steps") || !document["steps"].is_array())
    bad_input(file, "/steps", "a plan or cook script has an array of steps");
  const nlohmann::json& steps = document["steps"];
  for (size_t i = 0; i < steps.size(); ++i)
    if (!steps[i].is_object()) bad_input(file, "/steps/" + std::to_string(i), "a step is an object");
  return document;
}

nlohmann::json viewer_trajectory_json(const ViewerInput& message, const ViewerInput& segments,
                                      const ViewerInput& robot, const ViewerInput& kitchen) {
  const nlohmann::json& joints = message.document.is_object() ? message.document.value("joint_names", nlohmann::json()) : nlohmann::json();
  if (!joints.is_array() || joints.empty())
    bad_input(message.file, "/joint_names", "a JointTrajectory message names its joints");
  const nlohmann::json& points = message.document.value("points", nlohmann::json());
  if (!points.is_array() || points.empty()) bad_input(message.file, "/points", "a trajectory has points");
  for (size_t i = 0; i < points.size(); ++i) {
    const std::string path = "/points/" + std::to_string(i);
    if (!points[i].is_object()) bad_input(message.file, path, "a point is an object");
    if (!numbers(points[i].value("positions", nlohmann::json()), joints.size()))
      bad_input(message.file, path + "/positions", "one position per joint name");
    const nlohmann::json& velocities = points[i].value("velocities", nlohmann::json::array());
    if (!velocities.empty() && !numbers(velocities, joints.size()))
      bad_input(message.file, path + "/velocities", "none, or one velocity per joint name");
    const nlohmann::json& time = points[i].value("time_from_start", nlohmann::json());
    const bool ros2 = time.is_object() && time.contains("sec") && time.contains("nanosec");
    const bool ros1 = time.is_object() && time.contains("secs") && time.contains("nsecs");
    if (!ros2 && !ros1) bad_input(message.file, path + "/time_from_start", "{sec, nanosec} or {secs, nsecs}");
  }
  const nlohmann::json& model = robot.document;
  const bool kinematics = model.is_object() && model.contains("arm_model") && model["arm_model"].is_object() &&
                          model["arm_model"].contains("kinematics");
  if (!kinematics) bad_input(robot.file, "/arm_model/kinematics", "a robot model gives its arms' kinematics");
  for (const char* parameter : {"d", "a", "alpha"})
    if (!numbers(model["arm_model"]["kinematics"].value(parameter, nlohmann::json()), 6))
      bad_input(robot.file, std::string("/arm_model/kinematics/") + parameter, "six numbers, one per joint");
  if (!model.contains("arms") || !model["arms"].is_array() || model["arms"].empty())
    bad_input(robot.file, "/arms", "a robot model lists its arms");
  if (!kitchen.document.is_null() && !kitchen.document.is_object())
    bad_input(kitchen.file, "", "an environment is an object");
  return {{"message", message.document}, {"segments", segments.document}, {"robot", model}, {"kitchen", kitchen.document}};
}

void write_viewer_page(std::ostream& out, const ViewerData& data) {
#ifdef FOONKB_VIEWER_BUILT
  const nlohmann::json page_data = {
      {"title", data.title}, {"graph", data.graph}, {"plan", data.plan}, {"trajectory", data.trajectory}};
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      << "<title>" << html_text(data.title) << " - foonkb</title>\n"
      << "<style>\n" << viewer::viewer_style.text << "</style>\n</head>\n<body>\n"
      << "<script type=\"application/json\" id=\"foonkb-data\">" << script_safe_json(page_data) << "</script>\n"
      << "<script>\n" << script_safe_code(viewer::viewer_script.text) << "</script>\n</body>\n</html>\n";
#else
  (void)out;
  (void)data;
  require_viewer_built();
#endif
}

}  // namespace foonkb
