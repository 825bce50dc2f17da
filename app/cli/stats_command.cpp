// foonkb stats: what the universe holds, and its most used objects and motions.
#include <iomanip>
#include <iostream>

#include "app/cli/command.h"
#include "app/cli/json_output.h"
#include "src/store/store.h"

namespace foonkb::cli {
namespace {

Json top_json(const std::vector<LabelCount>& top) {
  Json entries = Json::array();
  for (const LabelCount& entry : top) entries.push_back({{"label", entry.label}, {"units", entry.count}});
  return entries;
}

void print_top(const std::string& title, const std::vector<LabelCount>& top) {
  std::cout << title << ":\n";
  for (const LabelCount& entry : top) std::cout << "  " << std::right << std::setw(6) << entry.count << "  " << entry.label << "\n";
}

}  // namespace

void add_stats_command(CLI::App& app, const GlobalOptions& global) {
  auto top = std::make_shared<size_t>(10);
  auto as_json = std::make_shared<bool>(false);
  CLI::App* command = app.add_subcommand("stats", "Count recipes, units, object nodes, motions; the most used ones");
  command->add_option("--top", *top, "How many of the most used objects and motions to list")->capture_default_str();
  command->add_flag("--json", *as_json, "Print one JSON object instead of text");
  command->callback([&global, top, as_json] {
    const StoreStats stats = Store::open(global.existing_database()).stats(*top);
    if (*as_json) {
      print_json({{"recipes", stats.recipes}, {"units", stats.units}, {"occurrences", stats.occurrences},
                  {"object_nodes", stats.object_nodes}, {"object_labels", stats.objects}, {"states", stats.states},
                  {"motions", stats.motions}, {"top_objects", top_json(stats.top_objects)},
                  {"top_motions", top_json(stats.top_motions)}});
      return;
    }
    auto line = [](const char* name, size_t value) { std::cout << std::left << std::setw(16) << name << value << "\n"; };
    line("recipes", stats.recipes);
    line("units", stats.units);
    line("occurrences", stats.occurrences);
    line("object nodes", stats.object_nodes);
    line("object labels", stats.objects);
    line("states", stats.states);
    line("motions", stats.motions);
    print_top("most used objects (units)", stats.top_objects);
    print_top("most used motions (units)", stats.top_motions);
  });
}

}  // namespace foonkb::cli
