// foonkb search TEXT: recipes, objects, states and motions whose label contains TEXT
// (case-insensitive), with the number of units using each.
#include <iostream>

#include "app/cli/command.h"
#include "src/model/error.h"
#include "src/store/store.h"

namespace foonkb::cli {

void add_search_command(CLI::App& app, const GlobalOptions& global) {
  auto text = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand("search", "Find recipes, objects, states and motions by a part of their name");
  command->add_option("text", *text, "Text to look for (case-insensitive)")->required();
  command->callback([&global, text] {
    const std::vector<SearchHit> hits = Store::open(global.database_path()).search(*text);
    if (hits.empty()) throw Error(ErrorKind::NotFound, "nothing matches '" + *text + "'");
    for (const SearchHit& hit : hits)
      std::cout << hit.kind << "\t" << hit.id << "\t" << hit.text << "\t" << hit.units << (hit.units == 1 ? " unit\n" : " units\n");
  });
}

}  // namespace foonkb::cli
