// Plan files (--plan, either form: JSON when the text starts with '{', else one step a line): any
// bytes are a plan or a refusal. A plan whose steps name known motions with exactly their variables
// (the plans the planners write) writes out in both forms (plan_to_json, plan_to_text, as
// `plan --out` writes them) as files it reads again to the same plan; the text form is positional,
// so it cannot keep an argument name the motion does not declare.
#include <fstream>
#include <string>
#include <string_view>

#include "planner/task/plan.h"
#include "tests/fuzz/fuzz_input.h"
#include "tests/fuzz/shipped_data.h"

namespace {

bool as_planners_write(const foonkb::task::Plan& plan, const foonkb::task::MotionLibrary& library) {
  for (const foonkb::task::PlanStep& step : plan.steps) {
    const foonkb::task::Motion* motion = library.find_motion(step.motion);
    if (!motion || motion->name != step.motion || step.arguments.size() != motion->variables.size()) return false;
    for (size_t i = 0; i < step.arguments.size(); ++i)
      if (step.arguments[i].first != std::string_view(motion->variables[i].name).substr(1)) return false;
  }
  return true;
}

bool same_steps(const foonkb::task::Plan& a, const foonkb::task::Plan& b) {
  if (a.steps.size() != b.steps.size()) return false;
  for (size_t i = 0; i < a.steps.size(); ++i)
    if (a.steps[i].motion != b.steps[i].motion || a.steps[i].arguments != b.steps[i].arguments ||
        a.steps[i].scene != b.steps[i].scene)
      return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foonkb;
  const task::MotionLibrary& library = fuzz::shipped_library();
  fuzz::with_file(fuzz::text_of(data, size), ".plan", [&](const std::filesystem::path& file) {
    fuzz::refusal_allowed([&] {
      const task::Plan plan = task::read_plan(file, library);
      if (!as_planners_write(plan, library)) return;
      for (const std::string& written : {task::plan_to_json(plan, library), task::plan_to_text(plan, library)}) {
        std::ofstream(file, std::ios::binary | std::ios::trunc) << written;
        if (!same_steps(plan, task::read_plan(file, library))) __builtin_trap();
      }
    });
  });
  return 0;
}
