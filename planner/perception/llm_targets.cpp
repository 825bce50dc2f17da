#include "planner/perception/llm_targets.h"

#include <map>
#include <sstream>

#include "embedded/foonkb/llm/schemas.h"
#include "planner/llm/prompt_file.h"
#include "src/model/error.h"
#include "src/model/input_file.h"

namespace foonkb::perception {

namespace {

// The request body with image data replaced by a short placeholder, for a readable transcript.
nlohmann::json without_images(nlohmann::json body) {
  for (auto& message : body["messages"]) {
    if (!message["content"].is_array()) continue;
    for (auto& part : message["content"])
      if (part.value("type", "") == "image_url") {
        const std::string url = part["image_url"]["url"].get<std::string>();
        part["image_url"]["url"] = url.substr(0, url.find(',') + 1) + "<" + std::to_string(url.size()) + " characters>";
      }
  }
  return body;
}

// data/prompts/targets.json ($FOONKB_DATA_DIR/prompts/targets.json), read once.
const nlohmann::json& prompt_data() {
  static const nlohmann::json data = llm::load_prompt_file(
      "targets.json", "target estimator prompt file",
      {{"actions", "objects", "places", "more_places", "status", "subtitles", "this_scene", "no_subtitle", "scene",
        "examples", "schema", "refused"},
       {"kitchen", "scene"}});
  return data;
}

std::string words(const char* part) { return prompt_data()["user"][part].get<std::string>(); }

// Worked examples in other kitchens, so the model sees the reply format and an irrelevant scene.
std::string few_shot_examples() {
  const nlohmann::json& examples = prompt_data()["few_shot"];
  std::string text = words("examples");
  for (size_t i = 0; i < examples.size(); ++i)
    text += "\nExample " + std::to_string(i + 1) + ":\nKitchen: " + examples[i]["kitchen"].get<std::string>() +
            "\nScene: " + examples[i]["scene"].get<std::string>() + "\nReply: " + examples[i]["reply"].dump() + "\n";
  return text;
}

}  // namespace

LlmTargetEstimator::LlmTargetEstimator(llm::ChatClient& client, const task::MotionLibrary& library,
                                       const task::Environment& environment, const Lexicon& lexicon,
                                       LlmEstimateSettings settings)
    : client_(client), library_(library), environment_(environment), lexicon_(lexicon), settings_(settings),
      schema_(JsonSchema::embedded(llm::schemas::llm_targets)) {}

std::string LlmTargetEstimator::system_prompt() const { return llm::system_message(prompt_data()["system"]); }

std::string LlmTargetEstimator::user_prompt(const VideoInput& scenes, size_t scene,
                                            const std::vector<task::TargetState>& state_so_far) const {
  std::ostringstream text;
  text << words("actions") << "\n";
  for (const task::Motion& motion : library_.motions()) text << "- " << motion.name << ": " << motion.description << "\n";
  std::map<std::string, std::map<std::string, std::string>> current;
  for (const task::TargetState& target : state_so_far)
    for (const auto& [attribute, value] : target.attributes) current[target.object][attribute] = value;
  text << words("objects") << "\n";
  for (const task::EnvironmentObject& object : environment_.objects) {
    std::string place = object.place, status = task::Environment::attribute(object, "status");
    if (auto found = current.find(object.name); found != current.end()) {
      if (found->second.count("place")) place = found->second["place"];
      if (found->second.count("status")) status = found->second["status"];
    }
    text << "- " << object.name << " (" << task::kind_name(object.kind) << "): place " << place;
    if (!status.empty()) text << ", status " << status;
    text << "\n";
  }
  text << words("places") << " ";
  for (const task::Region& region : environment_.regions) text << region.name << ", ";
  for (const task::Hand& hand : environment_.hands) text << hand.name << ", ";
  text << words("more_places") << "\n";
  if (const task::AttributeSpec* status = library_.find_attribute("status")) {
    text << words("status");
    for (const std::string& value : status->values) text << " " << value;
    text << "\n";
  }
  const SceneInput& current_scene = scenes.scenes[scene];
  text << words("subtitles") << "\n";
  for (size_t i = scene > 0 ? scene - 1 : 0; i < scenes.scenes.size() && i <= scene + 1; ++i) {
    const SceneInput& other = scenes.scenes[i];
    text << (i == scene ? "- " + words("this_scene") + " " : "- scene ") << other.index << " (" << other.start << "-"
         << other.end << " s): " << (other.subtitle.empty() ? words("no_subtitle") : other.subtitle) << "\n";
  }
  text << llm::filled(llm::filled(words("scene"), "scene", std::to_string(current_scene.index)), "scenes",
                      std::to_string(scenes.scenes.size()))
       << "\n";
  text << few_shot_examples() << "\n";
  text << words("schema") << "\n" << schema_.document().dump();
  return text.str();
}

std::vector<task::TargetState> LlmTargetEstimator::parse_reply(const std::string& content, bool& relevant) const {
  // The one JSON reader (src/model/input_file.h): UTF-8, control characters, depth, numbers.
  nlohmann::json reply;
  try {
    reply = parse_json(content, "LLM reply");
  } catch (const Error& error) {
    throw Error(ErrorKind::BadInput, "the reply is not JSON: " + describe(error.where()) + error.message(), {"LLM reply"});
  }
  schema_.require_valid(reply, "LLM reply");
  relevant = reply["relevant"].get<bool>();
  const task::AttributeSpec* status = library_.find_attribute("status");
  std::vector<task::TargetState> targets;
  for (size_t i = 0; i < reply["targets"].size(); ++i) {
    const nlohmann::json& item = reply["targets"][i];
    const std::string path = "/targets/" + std::to_string(i);
    const std::string object = item["object"].get<std::string>();
    const task::EnvironmentObject* known = environment_.find_object(object);
    if (!known && !environment_.find_hand(object))
      throw Error(ErrorKind::BadInput, "'" + object + "' is not an object of the kitchen", {"LLM reply", 0, path + "/object"});
    task::TargetState target{known ? known->name : environment_.find_hand(object)->name, {}, {}};
    if (item.contains("place")) {
      const std::string place = item["place"].get<std::string>();
      const auto* region = environment_.find_region(place);
      const auto* holder = environment_.find_object(place);
      const auto* hand = environment_.find_hand(place);
      if (!region && !hand && !(holder && (holder->kind == task::EntityKind::Container || holder->kind == task::EntityKind::Machine)))
        throw Error(ErrorKind::BadInput, "'" + place + "' is not a region, hand, container or machine of the kitchen",
                    {"LLM reply", 0, path + "/place"});
      target.attributes.emplace_back("place", region ? region->name : hand ? hand->name : holder->name);
    }
    if (item.contains("status")) {
      const std::string value = item["status"].get<std::string>();
      if (!status || std::find(status->values.begin(), status->values.end(), value) == status->values.end())
        throw Error(ErrorKind::BadInput, "'" + value + "' is not a status the motion library declares",
                    {"LLM reply", 0, path + "/status"});
      target.attributes.emplace_back("status", value);
    }
    if (item.contains("contents")) {
      std::vector<std::string> contents;
      for (size_t j = 0; j < item["contents"].size(); ++j) {
        const std::string name = item["contents"][j].get<std::string>();
        const task::EnvironmentObject* inside = environment_.find_object(name);
        if (!inside)
          throw Error(ErrorKind::BadInput, "'" + name + "' is not an object of the kitchen",
                      {"LLM reply", 0, path + "/contents/" + std::to_string(j)});
        contents.push_back(inside->name);
      }
      target.contents = contents;
    }
    targets.push_back(std::move(target));
  }
  return targets;
}

EstimatedTargets LlmTargetEstimator::estimate(const VideoInput& scenes, const std::filesystem::path& grid_folder,
                                              const std::string& recipe, nlohmann::json& transcript) {
  // The offline estimate is the fallback for scenes the LLM cannot answer well.
  EstimatedTargets result = LexiconTargetEstimator(lexicon_, environment_).estimate(scenes, recipe);
  if (!transcript.is_array()) transcript = nlohmann::json::array();
  std::vector<task::TargetState> state_so_far;
  const llm::ReplyFormat format{"scene_targets", schema_.document(), false};
  for (size_t i = 0; i < scenes.scenes.size(); ++i) {
    const SceneInput& scene = scenes.scenes[i];
    task::TargetScene& target_scene = result.targets.scenes[i];
    if (!scene.relevant && !settings_.irrelevant_scenes_too) continue;
    llm::ChatRequest request;
    request.messages.push_back(llm::ChatMessage::system(system_prompt()));
    llm::ChatMessage user = llm::ChatMessage::user(user_prompt(scenes, i, state_so_far));
    if (!scene.grid.empty()) user.add_image(llm::data_url("image/jpeg", read_file(grid_folder / scene.grid, "scene's grid image")));
    request.messages.push_back(std::move(user));
    request.reply_format = format;
    bool accepted = false;
    for (int round = 1; round <= settings_.max_rounds && !accepted; ++round) {
      const llm::ChatReply reply = client_.complete(request);
      nlohmann::json entry = {{"scene", scene.index}, {"round", round},
                              {"request", without_images(client_.request_body(request))},
                              {"reply", reply.content}};
      try {
        bool relevant = true;
        std::vector<task::TargetState> targets = parse_reply(reply.content, relevant);
        target_scene.relevant = relevant;
        target_scene.targets = relevant ? targets : std::vector<task::TargetState>{};
        target_scene.description = "LLM";
        entry["verdict"] = "accepted";
        accepted = true;
      } catch (const Error& error) {
        entry["verdict"] = std::string("refused: ") + error.what();
        request.messages.push_back(llm::ChatMessage::assistant(llm::bounded_echo(reply.content, client_.settings().max_echo_bytes)));
        request.messages.push_back(llm::ChatMessage::user(llm::filled(words("refused"), "reason", error.what())));
      }
      transcript.push_back(std::move(entry));
    }
    if (!accepted)
      result.notes.push_back("scene " + std::to_string(scene.index) + ": the LLM's replies were refused " +
                             std::to_string(settings_.max_rounds) + " times; the lexicon estimate is used");
    for (const task::TargetState& target : target_scene.targets) state_so_far.push_back(target);
  }
  return result;
}

}  // namespace foonkb::perception
