// salad_family: the k-vegetable salad, a recipe that grows by one scene and one object per k, for
// plan_bench and the task tests. Scene i (1..k) cuts the i-th vegetable on the board and puts it in
// the bowl; scene k + 1 tosses them all in the bowl. Every scene needs the knife or the board again,
// so a plan that solves one scene at a time puts them down and picks them up once a scene, where the
// shortest plan cuts everything with one pick of the knife. Deterministic; k is 1 to 12.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace foonkb::bench {

// The vegetables, in the order the scenes take them; the family's largest k is their count.
inline const std::vector<std::string> salad_vegetables = {"onion",  "tomato", "cucumber", "carrot",  "pepper",  "celery",
                                                   "radish", "lettuce", "cabbage", "zucchini", "eggplant", "beet"};

// Which of the kitchen's objects the salad's kitchen keeps besides the vegetables.
enum class SaladKitchen {
  Utensils,  // the knife, cutting board, bowl and chopsticks: 4 + k objects
  Whole,     // every object not named like a vegetable (the kitchen's own onion and tomato): 16 + k in dual UR3e
};

// The kitchen of the k-vegetable salad: `kitchen`'s regions and hands (the dual UR3e kitchen's), the
// objects `which` keeps, and `k` distinct vegetables taking turns between the two storage regions, so
// each vegetable is reached by one hand and every hand reaches the board on the Workspace: every k is
// solvable.
inline nlohmann::json salad_environment(const nlohmann::json& kitchen, size_t k,
                                        SaladKitchen which = SaladKitchen::Utensils) {
  nlohmann::json environment = {{"name", "salad_" + std::to_string(k)},
                                {"description", "plan_bench: a " + std::to_string(k) + "-vegetable salad"},
                                {"regions", kitchen.at("regions")},
                                {"hands", kitchen.at("hands")},
                                {"objects", nlohmann::json::array()}};
  for (const nlohmann::json& object : kitchen.at("objects")) {
    const std::string name = object.at("name").get<std::string>();
    const bool kept = which == SaladKitchen::Whole
                          ? std::find(salad_vegetables.begin(), salad_vegetables.end(), name) == salad_vegetables.end()
                          : name == "knife" || name == "cutting board" || name == "bowl" || name == "chopsticks";
    if (kept) environment["objects"].push_back(object);
  }
  for (size_t i = 0; i < k; ++i) {
    // Left storage columns at x = -0.60 and -0.40; Right storage in a column at x = 0.34, clear of the utensils.
    const bool left = i % 2 == 0;
    const size_t row = i / 2;
    const double x = left ? (row % 2 == 0 ? -0.60 : -0.40) : 0.34;
    const double y = left ? 0.14 + 0.14 * static_cast<double>(row / 2) : 0.12 + 0.09 * static_cast<double>(row);
    environment["objects"].push_back({{"name", salad_vegetables.at(i)},
                                      {"type", "ingredient"},
                                      {"form", "solid"},  // pepper, by its label a spice, is a vegetable here
                                      {"place", left ? "Left storage" : "Right storage"},
                                      {"status", "whole"},
                                      {"geometry", {{"shape", "cylinder"}, {"radius", 0.035}, {"height", 0.06}}},
                                      {"position", {x, y, 0.01}}});
  }
  return environment;
}

// One scene per vegetable (cut, in the bowl), then a last scene tossing them all in the bowl.
inline nlohmann::json salad_targets(size_t k) {
  nlohmann::json scenes = nlohmann::json::array();
  nlohmann::json tossed = nlohmann::json::array();
  nlohmann::json in_bowl = nlohmann::json::array();
  for (size_t i = 0; i < k; ++i) {
    const std::string& vegetable = salad_vegetables.at(i);
    const double start = 10.0 * static_cast<double>(i);
    scenes.push_back({{"subtitle", "Cut the " + vegetable},
                      {"description", "cut the " + vegetable + " on the board and put it in the bowl"},
                      {"start", start},
                      {"end", start + 10.0},
                      {"relevant", true},
                      {"targets", {{{"object", vegetable}, {"place", "bowl"}, {"status", "cut"}}}}});
    tossed.push_back({{"object", vegetable}, {"status", "mixed"}});
    in_bowl.push_back(vegetable);
  }
  tossed.push_back({{"object", "bowl"}, {"contents", in_bowl}});
  const double start = 10.0 * static_cast<double>(k);
  scenes.push_back({{"subtitle", "Toss the salad"},
                    {"description", "mix the vegetables in the bowl"},
                    {"start", start},
                    {"end", start + 10.0},
                    {"relevant", true},
                    {"targets", tossed}});
  return {{"recipe", "salad_" + std::to_string(k)},
          {"title", std::to_string(k) + "-vegetable salad"},
          {"scenes", scenes}};
}

}  // namespace foonkb::bench
