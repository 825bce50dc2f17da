#include "importers/video/subtitle.h"

#include <algorithm>
#include <sstream>

#include "src/model/error.h"
#include "src/model/input_file.h"
#include "src/model/input_text.h"
#include "src/model/text.h"

namespace foonkb::video {

namespace {

// Hand-written scanners, linear in the line and without recursion: std::regex recurses per
// character and overflows the stack on a long line.

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

// The digits at `at` (advanced past them), at least `fewest` and at most `most`; false otherwise.
bool digits(std::string_view text, size_t& at, size_t fewest, size_t most, int& value) {
  const size_t begin = at;
  value = 0;
  while (at < text.size() && is_digit(text[at]) && at - begin < most) value = value * 10 + (text[at++] - '0');
  return at - begin >= fewest && (at == text.size() || !is_digit(text[at]));
}

// "HH:MM:SS,mmm" (SRT; "." accepted too) or "[HH:]MM:SS.mmm" (VTT) -> seconds; false when malformed.
bool parse_timestamp(std::string_view text, bool vtt, double& seconds) {
  int fields[4] = {0, 0, 0, 0};  // hours, minutes, seconds, milliseconds
  const size_t colons = static_cast<size_t>(std::count(text.begin(), text.end(), ':'));
  if (colons != 2 && !(vtt && colons == 1)) return false;
  size_t at = 0;
  if (colons == 2 && (!digits(text, at, 1, 3, fields[0]) || at == text.size() || text[at++] != ':')) return false;
  if (!digits(text, at, 2, 2, fields[1]) || at == text.size() || text[at++] != ':') return false;
  if (!digits(text, at, 2, 2, fields[2]) || at == text.size()) return false;
  const char separator = text[at++];
  if (separator != '.' && (vtt || separator != ',')) return false;
  if (!digits(text, at, 3, 3, fields[3]) || at != text.size()) return false;
  if (fields[1] > 59 || fields[2] > 59) return false;
  seconds = fields[0] * 3600.0 + fields[1] * 60.0 + fields[2] + fields[3] / 1000.0;
  return true;
}

// "start --> end [settings]": the two timestamps' text; false when the line is not a timing line.
bool split_timing_line(std::string_view line, std::string_view& start, std::string_view& end) {
  size_t at = 0;
  const auto skip_spaces = [&] {
    const size_t begin = at;
    while (at < line.size() && is_space(line[at])) ++at;
    return at > begin;
  };
  const auto token = [&] {
    const size_t begin = at;
    while (at < line.size() && !is_space(line[at])) ++at;
    return line.substr(begin, at - begin);
  };
  skip_spaces();
  start = token();
  if (start.empty() || !skip_spaces() || token() != "-->" || !skip_spaces()) return false;
  end = token();
  return !end.empty() && (at == line.size() || is_space(line[at]));  // settings follow a space
}

// The line without markup such as <i> or VTT voice tags; a '<' that is never closed stays.
std::string without_markup(std::string_view line) {
  std::string plain;
  for (size_t at = 0; at < line.size();) {
    const size_t open = line.find('<', at);
    const size_t close = open == std::string_view::npos ? open : line.find('>', open);
    if (close == std::string_view::npos) {
      plain += line.substr(at);
      break;
    }
    plain += line.substr(at, open - at);
    at = close + 1;
  }
  return plain;
}

}  // namespace

std::vector<Subtitle> read_subtitle_file(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
  if (extension != ".srt" && extension != ".vtt")
    throw Error(ErrorKind::BadInput, "subtitle file must be .srt or .vtt, got '" + extension + "'", {name});
  const bool vtt = extension == ".vtt";
  std::string content = read_file(file, "subtitle file");
  if (content.rfind("\xEF\xBB\xBF", 0) == 0) content.erase(0, 3);  // byte-order mark

  require_clean_lines(content, name);

  std::vector<std::string> lines;
  std::istringstream stream(content);
  for (std::string line; std::getline(stream, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }

  size_t at = 0;
  if (vtt) {
    if (lines.empty() || lines[0].rfind("WEBVTT", 0) != 0)
      throw Error(ErrorKind::BadInput, "a WebVTT file must start with 'WEBVTT'", {name, 1});
    ++at;
  }
  std::vector<Subtitle> cues;
  while (at < lines.size()) {
    if (trim(lines[at]).empty()) { ++at; continue; }
    // A block: optional identifier line, the timing line, text lines up to a blank line.
    size_t block_end = at;
    while (block_end < lines.size() && !trim(lines[block_end]).empty()) ++block_end;
    const std::string first(trim(lines[at]));
    if (vtt && (first.rfind("NOTE", 0) == 0 || first == "STYLE" || first == "REGION")) { at = block_end; continue; }
    size_t timing_line = at;
    if (first.find("-->") == std::string::npos) ++timing_line;  // identifier (SRT number or VTT cue id)
    const int line_number = static_cast<int>(timing_line) + 1;
    std::string_view start, end;
    if (timing_line >= block_end || !split_timing_line(lines[timing_line], start, end))
      throw Error(ErrorKind::BadInput, "expected a timing line 'start --> end'", {name, line_number});
    Subtitle cue;
    cue.line = line_number;
    // A quoted timestamp is cut short: the line limit allows 64 kB of digits.
    const auto quoted = [](std::string_view text) { return std::string(text.substr(0, 40)) + (text.size() > 40 ? "..." : ""); };
    if (!parse_timestamp(start, vtt, cue.start))
      throw Error(ErrorKind::BadInput, "bad start timestamp '" + quoted(start) + "'", {name, line_number, "start"});
    if (!parse_timestamp(end, vtt, cue.end))
      throw Error(ErrorKind::BadInput, "bad end timestamp '" + quoted(end) + "'", {name, line_number, "end"});
    if (cue.end <= cue.start)
      throw Error(ErrorKind::BadInput, "cue ends at or before it starts", {name, line_number, "end"});
    for (size_t text_line = timing_line + 1; text_line < block_end; ++text_line) {
      // Markup such as <i> or VTT voice tags is not part of what was said.
      const std::string markup_free = without_markup(lines[text_line]);
      const std::string plain(trim(markup_free));
      if (plain.empty()) continue;
      if (!cue.text.empty()) cue.text += ' ';
      cue.text += plain;
    }
    if (!cues.empty() && cue.start < cues.back().end)
      throw Error(ErrorKind::BadInput,
                  "cue overlaps the previous one (line " + std::to_string(cues.back().line) + ")",
                  {name, line_number, "start"});
    cues.push_back(std::move(cue));
    at = block_end;
  }
  return cues;
}

const Subtitle* cue_at(const std::vector<Subtitle>& cues, double seconds) {
  auto after = std::upper_bound(cues.begin(), cues.end(), seconds,
                                [](double time, const Subtitle& cue) { return time < cue.start; });
  if (after == cues.begin()) return nullptr;
  const Subtitle& candidate = *std::prev(after);
  return seconds < candidate.end ? &candidate : nullptr;
}

void to_json(nlohmann::json& json, const Subtitle& subtitle) {
  json = {{"start", subtitle.start}, {"end", subtitle.end}, {"text", subtitle.text}};
  if (subtitle.line) json["line"] = subtitle.line;
  if (subtitle.samples) json["samples"] = subtitle.samples;
}

void from_json(const nlohmann::json& json, Subtitle& subtitle) {
  subtitle.start = json.at("start").get<double>();
  subtitle.end = json.at("end").get<double>();
  subtitle.text = json.at("text").get<std::string>();
  subtitle.line = json.value("line", 0);
  subtitle.samples = json.value("samples", size_t{0});
}

}  // namespace foonkb::video
