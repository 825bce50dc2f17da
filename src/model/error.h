// Error: the one error type of foonkb. It says what failed, where (file:line, a field or JSON
// path, a plan step), and which kind of failure it is; the CLI maps the kind to an exit code.
#pragma once

#include <stdexcept>
#include <string>

namespace foonkb {

enum class ErrorKind {
  Usage = 1,     // the command line is wrong
  BadInput = 2,  // an input file, reply or database is malformed or of another version
  NotFound = 3,  // a named thing (recipe, unit, goal, tree) does not exist
  Failed = 4,    // the environment failed: I/O, SQLite, network
  NotBuilt = 5,  // this build left the part out (the browser viewer, configured without its npm packages)
};

// Where an error was found; every field is optional.
struct Location {
  std::string file;   // path of the input
  int line = 0;       // 1-based line, 0 when not line-oriented
  std::string field;  // field name or JSON path such as "/objects/3/place"
  int step = -1;      // 0-based plan step, -1 when not about a plan
};

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& message, Location where = {});

  ErrorKind kind() const { return kind_; }
  const Location& where() const { return where_; }
  // The message without the location prefix.
  const std::string& message() const { return message_; }

 private:
  ErrorKind kind_;
  Location where_;
  std::string message_;
};

// "file:line: field: " for the parts that are set.
std::string describe(const Location& where);

}  // namespace foonkb
