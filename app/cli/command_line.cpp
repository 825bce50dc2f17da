#include "app/cli/command_line.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <nlohmann/json.hpp>

#include "src/model/error.h"
#include "src/model/text.h"

namespace foonkb::cli {

std::filesystem::path GlobalOptions::database_path() const {
  if (!database.empty()) return database;
  if (const char* from_environment = std::getenv("FOONKB_DB"); from_environment && *from_environment)
    return from_environment;
  return "foonkb.db";
}

std::filesystem::path GlobalOptions::existing_database() const {
  const std::filesystem::path path = database_path();
  if (!Store::exists(path))
    throw Error(ErrorKind::NotFound, "no knowledge base here (run foonkb import first, or name one with --db)",
                Location{.file = path.string()});
  return path;
}

void add_llm_mode_option(CLI::App& command, std::string& mode) {
  command.add_option("--llm-mode", mode, "llm planner: recipe (one conversation for the whole recipe, default) or scene "
                                         "(one per scene, each with its own rounds)")
      ->check(CLI::IsMember({"recipe", "scene"}));
}

std::string helper_summary(std::string_view name) {
  for (const HelperCommand& helper : helper_commands)
    if (helper.name == name) return std::string(helper.summary);
  throw Error(ErrorKind::Failed, "no helper command '" + std::string(name) + "'");
}

namespace {

// The commands and options of `app` as JSON, for the build step that writes the bash completion
// and the man page (cmake/CliDocs.cmake): each app its name, description, options and commands.
nlohmann::ordered_json described(const CLI::App& app) {
  nlohmann::ordered_json options = nlohmann::ordered_json::array(), commands = nlohmann::ordered_json::array();
  for (const CLI::Option* option : app.get_options()) {
    std::vector<std::string> names;
    for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
    for (const std::string& name : option->get_snames()) names.push_back("-" + name);
    nlohmann::ordered_json entry{{"names", names},
                                 {"value", option->get_positional() || option->get_type_size() > 0 ? option->get_type_name() : ""},
                                 {"positional", option->get_positional() && !option->nonpositional()},
                                 {"description", option->get_description()}};
    if (entry["positional"]) entry["names"] = {option->get_name()};
    options.push_back(std::move(entry));
  }
  for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) commands.push_back(described(*command));
  return {{"name", app.get_name()}, {"description", app.get_description()}, {"options", options}, {"commands", commands}};
}

const CLI::Option* option_named(const CLI::App* app, const std::string& name) {
  for (; app; app = app->get_parent())
    if (const CLI::Option* option = app->get_option_no_throw(name)) return option;
  return nullptr;
}

// Where argv names a command ("foonkb imprt", "foonkb show units 42"), the word must be one of the
// commands there: else Error(Usage) names it and the closest command.
void check_command_words(CLI::App& app, int argc, char** argv) {
  CLI::App* current = &app;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--") return;
    if (word.size() > 1 && word[0] == '-') {
      const CLI::Option* option = word.find('=') == std::string::npos ? option_named(current, word) : nullptr;
      if (option && option->get_items_expected_max() > 0) ++i;  // its value
      continue;
    }
    const std::vector<CLI::App*> commands = current->get_subcommands([](CLI::App*) { return true; });
    if (commands.empty()) return;
    CLI::App* named = nullptr;
    std::vector<std::string> names;
    for (CLI::App* command : commands) {
      if (command->check_name(word)) named = command;
      names.push_back(command->get_name());
    }
    if (!named) {
      const std::string where = current == &app ? "" : " of '" + current->get_name() + "'";
      throw Error(ErrorKind::Usage, "unknown command '" + word + "'" + where + did_you_mean(closest_match(word, names)) +
                                        " (see --help)");
    }
    current = named;
  }
}

// The message of an option no command knows, with the closest option of the command given.
std::string unknown_options(CLI::App& app) {
  CLI::App* command = &app;
  for (std::vector<CLI::App*> chosen; !(chosen = command->get_subcommands()).empty();) command = chosen.front();
  std::vector<std::string> names;
  for (const CLI::App* at = command; at; at = at->get_parent())
    for (const CLI::Option* option : at->get_options())
      for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
  std::string message;
  for (const std::string& word : app.remaining(true)) {
    if (word.size() < 2 || word[0] != '-') continue;
    message += (message.empty() ? "" : "; ") + ("unknown option '" + word.substr(0, word.find('=')) + "'") +
               (command == &app ? "" : " for '" + command->get_name() + "'") +
               did_you_mean(closest_match(word.substr(0, word.find('=')), names));
  }
  return message;
}

}  // namespace

int run_command_line(int argc, char** argv, const CommandRegistration& add_commands) {
  CLI::App app{"foonkb: a FOON knowledge base and task/motion planner for robot cooking"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "foonkb " FOONKB_VERSION);
  app.fallthrough();  // a global option (--db) after the command too
  GlobalOptions options;
  app.add_option("--db", options.database, "knowledge base: a SQLite file or a postgresql:// URL (default $FOONKB_DB or ./foonkb.db)");
  // A second writer waits for the universe, saying so, instead of failing at once.
  const auto wait_for = [](double seconds) {
    Store::wait_when_busy({std::chrono::milliseconds(static_cast<long long>(seconds * 1000)),
                           [](const std::string& message) { std::cerr << "foonkb: " << message << "\n"; }});
  };
  wait_for(60);
  app.add_option_function<double>("--wait", wait_for,
                                  "seconds to wait for a universe another process is writing (default 60)")
      ->check(CLI::NonNegativeNumber);
  try {
    add_commands(app, options);
    if (const char* describe = std::getenv("FOONKB_DESCRIBE_COMMANDS"); describe && *describe) {
      std::cout << described(app).dump(1) << "\n";
      return 0;
    }
    check_command_words(app, argc, argv);
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // An unknown option explains the failure better than what its absence made CLI11 miss.
    if (const std::string unknown = error.get_exit_code() != 0 ? unknown_options(app) : ""; !unknown.empty()) {
      std::cerr << "foonkb: " << unknown << " (see --help)\n";
      return static_cast<int>(ErrorKind::Usage);
    }
    return app.exit(error) == 0 ? 0 : static_cast<int>(ErrorKind::Usage);
  } catch (const Error& error) {
    std::cerr << "foonkb: " << error.what() << "\n";
    return static_cast<int>(error.kind());
  } catch (const std::exception& error) {
    std::cerr << "foonkb: " << error.what() << "\n";
    return static_cast<int>(ErrorKind::Failed);
  }
  return 0;
}

Recipe chosen_recipe(Store& store, const std::string& name, const std::string& kind) {
  std::optional<Recipe> recipe = store.recipe(name, kind);
  if (!recipe) {
    std::vector<std::string> names;
    for (const SourceRecord& record : store.sources())
      if (std::find(names.begin(), names.end(), record.source.name) == names.end()) names.push_back(record.source.name);
    throw Error(ErrorKind::NotFound, "no recipe named '" + name + "'" + (kind.empty() ? "" : " of kind " + kind) +
                                         " (see foonkb recipes)" + did_you_mean(name, names));
  }
  std::vector<std::string> kinds;
  for (const SourceRecord& record : store.sources(name))
    if (kind.empty() || record.source.kind == kind) kinds.push_back(record.source.kind);
  if (kinds.size() > 1) {
    std::string listed;
    for (const std::string& each : kinds) listed += (listed.empty() ? "" : ", ") + each;
    std::cerr << "foonkb: warning: " << kinds.size() << " sources are named '" << name << "' (" << listed
              << "); this is the newest, of kind " << recipe->source.kind << " (choose one with --kind)\n";
  }
  return std::move(*recipe);
}

std::string merged_line(const MergeReport& merged) {
  return "merged: " + (merged.source_was_known ? std::string("already known, nothing added")
                                               : std::to_string(merged.units_new) + " new units, " +
                                                     std::to_string(merged.objects_new) + " new object nodes");
}

void exit_without_teardown() {
  std::cout.flush();
  std::cerr.flush();
  if (!std::cout) {
    std::cerr << "foonkb: writing to the standard output failed\n";
    std::_Exit(static_cast<int>(ErrorKind::Failed));
  }
  std::_Exit(0);
}

const HelperCommand* requested_helper(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view argument = argv[i];
    if (argument == "--db" || argument == "--wait") {
      ++i;  // its value
      continue;
    }
    if (argument.starts_with("--db=") || argument.starts_with("--wait=")) continue;
    if (argument.starts_with("-")) return nullptr;  // --help, or an option CLI11 will refuse
    for (const HelperCommand& helper : helper_commands)
      if (helper.name == argument) return &helper;
    return nullptr;
  }
  return nullptr;
}

int run_helper(const HelperCommand& helper, char** argv) {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  const std::filesystem::path executable = self.parent_path() / ("foonkb-" + std::string(helper.name));
  if (!error) execv(executable.c_str(), argv);
  std::cerr << "foonkb: cannot run " << executable.string() << " for '" << helper.name
            << "': " << (error ? error.message() : std::strerror(errno)) << "\n";
  return static_cast<int>(ErrorKind::Failed);
}

}  // namespace foonkb::cli
