#include "app/cli/command_line.h"

#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include "src/model/error.h"

namespace foonkb::cli {

std::filesystem::path GlobalOptions::database_path() const {
  if (!database.empty()) return database;
  if (const char* from_environment = std::getenv("FOONKB_DB"); from_environment && *from_environment)
    return from_environment;
  return "foonkb.db";
}

std::string helper_summary(std::string_view name) {
  for (const HelperCommand& helper : helper_commands)
    if (helper.name == name) return std::string(helper.summary);
  throw Error(ErrorKind::Failed, "no helper command '" + std::string(name) + "'");
}

int run_command_line(int argc, char** argv, const CommandRegistration& add_commands) {
  CLI::App app{"foonkb: a FOON knowledge base and task/motion planner for robot cooking"};
  app.require_subcommand(1);
  GlobalOptions options;
  app.add_option("--db", options.database, "SQLite knowledge base (default $FOONKB_DB or ./foonkb.db)");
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
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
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
