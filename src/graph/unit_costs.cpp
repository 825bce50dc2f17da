#include "src/graph/unit_costs.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "src/model/error.h"
#include "src/model/input_file.h"
#include "src/model/identity.h"

namespace foonkb {
namespace {

double cost_at(const nlohmann::json& value, const std::filesystem::path& path, const std::string& pointer) {
  if (!value.is_number() || !std::isfinite(value.get<double>()) || value.get<double>() < 0)
    throw Error(ErrorKind::BadInput, "expected a finite, non-negative number",
                Location{.file = path.string(), .field = pointer});
  return value.get<double>();
}

}  // namespace

UnitCosts UnitCosts::read_file(const std::filesystem::path& path) {
  const Location file{.file = path.string()};
  const nlohmann::json document = read_json_file(path, "costs file");
  if (!document.is_object())
    throw Error(ErrorKind::BadInput, "expected {\"default\": cost, \"motions\": {motion: cost}}", file);
  UnitCosts costs;
  for (const auto& [name, value] : document.items()) {
    if (name == "default") {
      costs.default_cost_ = cost_at(value, path, "/default");
    } else if (name == "motions") {
      if (!value.is_object())
        throw Error(ErrorKind::BadInput, "expected an object of motion costs", Location{file.file, 0, "/motions"});
      for (const auto& [motion, cost] : value.items())
        costs.by_motion_[normalize_label(motion)] = cost_at(cost, path, "/motions/" + motion);
    } else {
      throw Error(ErrorKind::BadInput, "unknown key (expected \"default\" or \"motions\")",
                  Location{file.file, 0, "/" + name});
    }
  }
  return costs;
}

}  // namespace foonkb
