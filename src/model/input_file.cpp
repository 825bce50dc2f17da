#include "src/model/input_file.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "src/model/error.h"
#include "src/model/input_limits.h"
#include "src/model/text.h"
#include "src/model/input_text.h"

namespace foonkb {
namespace {

using nlohmann::json;

// What of nlohmann's reason a refusal keeps: it quotes the last token read, which may be a whole
// string of the input.
constexpr size_t kReasonBytes = 300;

// nlohmann's reason without its "[json.exception...] " prefix, as valid UTF-8 (each byte of an
// invalid sequence it quotes written as \xNN) and at most kReasonBytes: refusals of LLM replies go
// back to the model inside JSON requests and into transcripts, which must stay valid JSON.
std::string printable_reason(std::string_view reason) {
  if (const size_t bracket = reason.find("] "); bracket != std::string_view::npos) reason.remove_prefix(bracket + 2);
  std::string result;
  while (!reason.empty() && result.size() < kReasonBytes) {
    const size_t bad = invalid_utf8_offset(reason);
    const std::string_view valid = reason.substr(0, std::min(bad, kReasonBytes - result.size()));
    result += valid;
    reason.remove_prefix(valid.size());
    if (bad != valid.size()) continue;  // the cap cut the valid part
    char escaped[5];
    std::snprintf(escaped, sizeof escaped, "\\x%02X", static_cast<unsigned char>(reason.front()));
    result += escaped;
    reason.remove_prefix(1);
  }
  if (!reason.empty()) {
    while (!result.empty() && (static_cast<unsigned char>(result.back()) & 0xC0) == 0x80) result.pop_back();
    if (!result.empty() && static_cast<unsigned char>(result.back()) >= 0xC0) result.pop_back();
    result += "...";
  }
  return result;
}

// Follows the parser's events to know the JSON path of the value being read, and refuses what no
// input may hold: nesting past the depth limit, numbers past the range, strings with control
// characters. nlohmann's own errors are thrown from inside the parse, so the path is known then too.
class JsonPathTracker {
 public:
  explicit JsonPathTracker(const std::string& file) : file_(file) {}

  bool see(json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        if (frames_.size() >= static_cast<size_t>(limits::kJsonDepth))
          fail("nested deeper than the limit of " + std::to_string(limits::kJsonDepth) + " arrays and objects");
        frames_.push_back({event == json::parse_event_t::array_start, 0, {}});
        break;
      case json::parse_event_t::key:
        frames_.back().key = parsed.get<std::string>();
        if (auto problem = json_string_problem(frames_.back().key)) fail("a key: " + *problem);
        break;
      case json::parse_event_t::value:
        check_value(parsed);
        advance();
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        frames_.pop_back();
        advance();
        break;
    }
    return true;
  }

  // "/units/3/label": where the parser is.
  std::string path() const {
    std::string path;
    for (const Frame& frame : frames_) {
      if (frame.array) {
        path += "/" + std::to_string(frame.index);
        continue;
      }
      if (frame.key.empty() && &frame == &frames_.back()) continue;  // an object before its first key
      std::string token;
      for (char c : frame.key) token += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
      path += "/" + token;
    }
    return path.empty() ? "/" : path;
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw Error(ErrorKind::BadInput, "JSON value refused: " + message, Location{.file = file_, .field = path()});
  }

 private:
  struct Frame {
    bool array;
    size_t index;
    std::string key;
  };

  void check_value(const json& value) const {
    const auto out_of_range = [](double magnitude) { return !(magnitude <= limits::kJsonNumber); };
    if ((value.is_number_float() && out_of_range(std::fabs(value.get<double>()))) ||
        (value.is_number_unsigned() && value.get<std::uint64_t>() > static_cast<std::uint64_t>(limits::kJsonNumber)) ||
        (value.is_number_integer() && !value.is_number_unsigned() &&
         out_of_range(std::fabs(static_cast<double>(value.get<std::int64_t>())))))
      fail("the number " + value.dump() + " is outside the range of +-1e15");
    if (value.is_string())
      if (auto problem = json_string_problem(value.get_ref<const std::string&>())) fail(*problem);
  }

  void advance() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }

  const std::string& file_;
  std::vector<Frame> frames_;
};

}  // namespace

std::string read_file(const std::filesystem::path& path, std::string_view what) {
  const Location file{.file = path.string()};
  const std::string cannot = "cannot read the " + std::string(what);
  std::error_code ignored;
  // Opening a folder succeeds on POSIX; only reading it fails, so say so first.
  if (std::filesystem::is_directory(path, ignored)) throw Error(ErrorKind::NotFound, cannot + ": it is a folder", file);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorKind::NotFound, cannot + ": " + std::strerror(errno), file);
  if (const auto size = std::filesystem::file_size(path, ignored); !ignored && size > limits::kFileBytes)
    throw Error(ErrorKind::BadInput,
                "the " + std::string(what) + " has " + std::to_string(size) + " bytes, more than the limit of " +
                    std::to_string(limits::kFileBytes),
                file);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) throw Error(ErrorKind::Failed, cannot + ": " + std::strerror(errno), file);
  return std::move(bytes).str();
}

nlohmann::json parse_json(std::string_view text, const std::string& file) {
  JsonPathTracker tracker(file);
  try {
    return json::parse(text, [&](int, json::parse_event_t event, json& parsed) { return tracker.see(event, parsed); });
  } catch (const json::parse_error& error) {
    // error.byte is 1-based: the lines before the offending byte.
    const size_t end = std::min(error.byte, text.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + (end > 0 ? end - 1 : 0), '\n'));
    // "[json.exception.parse_error.101] parse error at line 3, column 5: ...": kept from "parse error".
    throw Error(ErrorKind::BadInput, "not valid JSON: " + printable_reason(error.what()), Location{.file = file, .line = line});
  } catch (const json::out_of_range& error) {
    // A number too large for a double (1e400): no value can use it.
    tracker.fail("not a finite number: " + printable_reason(error.what()) + " (the range is +-1e15)");
  }
}

nlohmann::json read_json_file(const std::filesystem::path& path, std::string_view what) {
  return parse_json(read_file(path, what), path.string());
}

void refuse_unknown_keys(const nlohmann::json& object, std::initializer_list<std::string_view> known,
                         const std::string& file, const std::string& path) {
  if (!object.is_object()) return;
  for (const auto& [key, value] : object.items()) {
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::vector<std::string> names(known.begin(), known.end());
    const std::string suggestion = closest_match(key, names);
    throw Error(ErrorKind::BadInput,
                "unknown key \"" + key + "\"" +
                    (suggestion.empty() ? " (expected one of " + join(names, ", ") + ")" : did_you_mean(suggestion)),
                Location{file, 0, path + "/" + key});
  }
}

}  // namespace foonkb
