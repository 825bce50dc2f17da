// LexiconTargetEstimator: the offline target estimator. It grounds each relevant scene's subtitle
// in the kitchen's lexicon (kitchen_lexicon.h) and the environment's objects and writes the object
// states that must hold at the scene's end, in the task planner's targets format: "玉ねぎを切る" /
// "cut the onion" -> onion: status cut. A general word stands for the kitchen objects it names
// ("肉" the beef, "soy sauce" the seasoning: kitchen_objects_for). It writes what the subtitles say:
// a step the video leaves out is the planner's to find (universe_preparations.h).
// It follows the kitchen through the scenes, so that "牛肉を入れる" (no destination named) goes
// into the vessel on the stove, cooking cooks everything in that vessel, mixing with no
// container named ("dissolve the miso in the soup") mixes in that vessel, and serving
// "ご飯の上に" moves the vessel's contents to the container that holds the rice.
// Roles come from Japanese particles (を object, に/へ/の上に destination, で place) or English
// prepositions (in/into/on/onto/over/to: destination). What it cannot ground becomes a note.
#pragma once

#include <string>
#include <vector>

#include "planner/perception/scene_input.h"
#include "planner/task/environment.h"
#include "planner/task/targets.h"

namespace foonkb::perception {

struct EstimatedTargets {
  task::Targets targets;
  std::vector<std::string> notes;  // "scene 3: ..." for what could not be grounded
};

class LexiconTargetEstimator {
 public:
  // Both must outlive the estimator.
  LexiconTargetEstimator(const Lexicon& lexicon, const task::Environment& environment);

  // One targets scene per video scene, in order; irrelevant scenes carry no targets.
  EstimatedTargets estimate(const VideoInput& scenes, const std::string& recipe) const;

 private:
  const Lexicon& lexicon_;
  const task::Environment& environment_;
};

}  // namespace foonkb::perception
