// Plan: a task plan as robot actions, each an instance of a library motion, in two forms, both
// read and written. JSON (schema data/schemas/plan.schema.json):
//   {"recipe":"gyudon","steps":[{"motion":"Pick","object":"knife","hand":"Right hand",
//    "location":"Right storage","scene":2}, ...]}
// where a step's keys are the motion's variable names without '?' ("scene", the 1-based targets
// scene the step belongs to, is optional), and the paper's text form, one step a line with the
// arguments in the library's declared variable order ('#' starts a comment):
//   Pick | knife | Right hand | Right storage
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace foonkb::task {

class MotionLibrary;

struct PlanStep {
  std::string motion;
  // Variable name without '?' and value. From the text form of a motion the library does not
  // know, names are empty (the validator reports the unknown motion).
  std::vector<std::pair<std::string, std::string>> arguments;
  int scene = 0;  // 1-based targets scene, 0 when unknown
  int line = 0;   // 1-based line in a text file, 0 otherwise
  const std::string* argument(std::string_view name) const;  // nullptr when absent
};

struct Plan {
  std::string recipe;
  std::vector<PlanStep> steps;
};

// Reads either form (JSON when the first non-blank character is '{'); Error(BadInput) with the
// file and the JSON path or line of a malformed step, and for a plan of no step.
Plan read_plan(const std::filesystem::path& file, const MotionLibrary& library);
Plan parse_plan_json(std::string_view text, const std::string& file, const MotionLibrary& library);
Plan parse_plan_text(std::string_view text, const std::string& file, const MotionLibrary& library);

// Deterministic output: arguments in the library's declared order, one step a line.
std::string plan_to_json(const Plan& plan, const MotionLibrary& library);
std::string plan_to_text(const Plan& plan, const MotionLibrary& library);

}  // namespace foonkb::task
