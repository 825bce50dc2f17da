// foonkb import FILES...: reads FOON .txt/.json recipes and merges them into the universe, all in
// one transaction (a failing file leaves the database as it was), or with --keep-going one
// savepoint per file (the good files are committed, each bad one reported, exit 2).
#include <iostream>

#include "importers/recipe_reader.h"
#include "app/cli/command.h"
#include "src/model/error.h"
#include "src/store/store.h"

namespace foonkb::cli {
namespace {

struct ImportOptions {
  std::vector<std::string> files;
  bool keep_going = false, skip_bad_units = false, quiet = false, warnings = false;
};

struct Totals {
  size_t files = 0, units = 0, units_new = 0, objects_new = 0, warnings = 0, skipped = 0;
};

std::string plural(size_t count, const std::string& noun) {
  return std::to_string(count) + " " + noun + (count == 1 ? "" : "s");
}

void import_file(Store& store, const std::string& file, const ImportOptions& options, Totals& totals) {
  ReadResult read = read_recipe_file(file, ReadOptions{options.skip_bad_units});
  const MergeReport merged = store.merge(read.recipe);
  const size_t warnings = read.recipe.warnings.size(), skipped = read.skipped_units.size();
  totals.files += 1;
  totals.units += merged.units_seen;
  totals.units_new += merged.units_new;
  totals.objects_new += merged.objects_new;
  totals.warnings += warnings;
  totals.skipped += skipped;
  if (options.quiet) return;
  std::cout << read.recipe.source.name << ": ";
  if (merged.source_was_known)
    std::cout << "already imported (" << plural(merged.units_seen, "unit") << "), nothing added\n";
  else
    std::cout << plural(merged.units_seen, "unit") << ", " << plural(merged.units_new, "new unit") << ", "
              << plural(merged.objects_new, "new object") << ", " << plural(warnings, "warning") << ", "
              << skipped << " skipped\n";
  for (const std::string& unit : read.skipped_units) std::cout << "  skipped unit " << unit << "\n";
  if (options.warnings)
    for (const std::string& warning : read.recipe.warnings) std::cout << "  warning: " << warning << "\n";
}

void run_import(const GlobalOptions& global, const ImportOptions& options) {
  Store store = Store::open(global.database_path());
  Totals totals;
  std::vector<std::string> failed;
  try {
    store.transaction([&] {
      for (const std::string& file : options.files) {
        if (!options.keep_going) {
          import_file(store, file, options, totals);
          continue;
        }
        try {
          store.transaction([&] { import_file(store, file, options, totals); });  // a savepoint
        } catch (const Error& error) {
          if (error.kind() == ErrorKind::Failed && error.where().file != file) throw;  // the database, not the file
          std::cerr << "foonkb: " << error.what() << " (file not imported)\n";
          failed.push_back(file);
        }
      }
    });
  } catch (const Error& error) {
    throw Error(error.kind(), error.message() + "; nothing was imported", error.where());
  }
  std::cout << "total: " << plural(totals.files, "file") << ", " << plural(totals.units, "unit") << ", "
            << plural(totals.units_new, "new unit") << ", " << plural(totals.objects_new, "new object") << ", "
            << plural(totals.warnings, "warning") << ", " << totals.skipped << " skipped\n";
  if (!failed.empty())
    throw Error(ErrorKind::BadInput, plural(failed.size(), "file") + " of " + std::to_string(options.files.size()) +
                                         " not imported (listed above); the others were committed");
}

}  // namespace

void add_import_command(CLI::App& app, const GlobalOptions& global) {
  auto options = std::make_shared<ImportOptions>();
  CLI::App* command = app.add_subcommand("import", "Import FOON recipes (.txt text, .json JSON) into the universe");
  command->add_option("files", options->files, "FOON recipe files")->required();  // a missing one: NotFound, as everywhere
  command->add_flag("--keep-going", options->keep_going, "Commit the good files, report each bad one (exit 2)");
  command->add_flag("--skip-bad-units", options->skip_bad_units,
                    "Leave out units with structural errors, import the rest of the file, list each one skipped");
  command->add_flag("--quiet", options->quiet, "Print the total line only");
  command->add_flag("--warnings", options->warnings, "Print each warning (malformed or inconsistent times)");
  command->callback([&global, options] { run_import(global, *options); });
}

}  // namespace foonkb::cli
