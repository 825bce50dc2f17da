// foonkb db copy --from A --to B: copies a universe between databases, SQLite files and
// PostgreSQL URLs either way, exactly (Store::copy_into). B must be empty or new.
#include <iostream>

#include "app/cli/command.h"
#include "src/model/error.h"
#include "src/store/store.h"

namespace foonkb::cli {

void add_db_command(CLI::App& app, const GlobalOptions&) {
  CLI::App* command = app.add_subcommand("db", "Manage knowledge bases: copy one between SQLite and PostgreSQL");
  command->require_subcommand(1);
  auto from = std::make_shared<std::string>();
  auto to = std::make_shared<std::string>();
  CLI::App* copy = command->add_subcommand("copy", "Copy a universe exactly into an empty or new database");
  copy->add_option("--from", *from, "The database to copy: a SQLite file or a postgresql:// URL")->required();
  copy->add_option("--to", *to, "The empty or new database to copy into: a SQLite file or a postgresql:// URL")->required();
  copy->callback([from, to] {
    if (!Store::exists(*from))
      throw Error(ErrorKind::NotFound, "no knowledge base to copy", Location{.file = *from});
    Store source = Store::open(*from);
    Store target = Store::open(*to);
    const size_t rows = source.copy_into(target);
    const StoreStats stats = target.stats();
    std::cout << "copied " << rows << " rows: " << stats.recipes << " recipes, " << stats.units << " units, "
              << stats.object_nodes << " object nodes\n";
  });
}

}  // namespace foonkb::cli
