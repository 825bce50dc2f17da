#include "src/model/error.h"

namespace foonkb {

std::string describe(const Location& where) {
  std::string text;
  if (!where.file.empty()) {
    text += where.file;
    if (where.line > 0) text.append(":").append(std::to_string(where.line));
    text += ": ";
  }
  if (where.step >= 0) text.append("step ").append(std::to_string(where.step + 1)).append(": ");
  if (!where.field.empty()) text.append(where.field).append(": ");
  return text;
}

Error::Error(ErrorKind kind, const std::string& message, Location where)
    : std::runtime_error(describe(where) + message),
      kind_(kind),
      where_(std::move(where)),
      message_(message) {}

}  // namespace foonkb
