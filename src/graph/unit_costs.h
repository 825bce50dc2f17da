// UnitCosts: what executing one functional unit costs, by its motion. By default every unit costs 1,
// so a tree's total cost is its number of units. A costs file is JSON:
//   {"default": 1, "motions": {"pick-and-place": 0.5, "spread": 2}}
// Motion labels are normalised like every label; costs must be finite and non-negative.
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <unordered_map>

namespace foonkb {

class UnitCosts {
 public:
  UnitCosts() = default;
  // Throws Error(BadInput) naming the file and the JSON path of a bad value.
  static UnitCosts read_file(const std::filesystem::path& path);

  double of(const std::string& motion) const {  // `motion` canonical
    auto found = by_motion_.find(motion);
    return found == by_motion_.end() ? default_cost_ : found->second;
  }
  // The least cost any unit can have: a tree whose goal is d units above some unit costs at least
  // d times this, which bounds how deep an exact search needs to look.
  double least() const {
    double least = default_cost_;
    for (const auto& [motion, cost] : by_motion_) least = std::min(least, cost);
    return least;
  }

 private:
  double default_cost_ = 1;
  std::unordered_map<std::string, double> by_motion_;
};

}  // namespace foonkb
