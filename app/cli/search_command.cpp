// foonkb search TEXT: recipes, objects, states and motions whose label contains TEXT
// (case-insensitive), with the number of units using each.
#include <iostream>

#include "app/cli/command.h"
#include "app/cli/json_output.h"
#include "src/model/error.h"
#include "src/store/store.h"

namespace foonkb::cli {

void add_search_command(CLI::App& app, const GlobalOptions& global) {
  auto text = std::make_shared<std::string>();
  auto as_json = std::make_shared<bool>(false);
  CLI::App* command = app.add_subcommand("search", "Find recipes, objects, states and motions by a part of their name");
  command->add_option("text", *text, "Text to look for (case-insensitive)")->required();
  command->add_flag("--json", *as_json, "Print a JSON list of {kind, id, text, units} instead of text");
  command->callback([&global, text, as_json] {
    const std::vector<SearchHit> hits = Store::open(global.existing_database()).search(*text);
    if (hits.empty()) throw Error(ErrorKind::NotFound, "nothing matches '" + *text + "'");
    if (*as_json) {
      Json list = Json::array();
      for (const SearchHit& hit : hits) list.push_back({{"kind", hit.kind}, {"id", hit.id}, {"text", hit.text}, {"units", hit.units}});
      print_json(list);
      return;
    }
    for (const SearchHit& hit : hits)
      std::cout << hit.kind << "\t" << hit.id << "\t" << hit.text << "\t" << hit.units << (hit.units == 1 ? " unit\n" : " units\n");
  });
}

}  // namespace foonkb::cli
