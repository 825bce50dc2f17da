#include "importers/video/subtitle.h"

#include <algorithm>
#include <regex>
#include <sstream>

#include "src/model/text.h"
#include "src/model/error.h"
#include "src/model/input_file.h"
#include "src/model/text.h"

namespace foonkb::video {

namespace {

// "HH:MM:SS,mmm" (SRT) or "[HH:]MM:SS.mmm" (VTT) -> seconds; false when malformed.
bool parse_timestamp(const std::string& text, bool vtt, double& seconds) {
  static const std::regex srt(R"((\d{1,3}):([0-5]\d):([0-5]\d)[,.](\d{3}))");
  static const std::regex webvtt(R"((?:(\d{1,3}):)?([0-5]\d):([0-5]\d)\.(\d{3}))");
  std::smatch match;
  if (!std::regex_match(text, match, vtt ? webvtt : srt)) return false;
  const double hours = match[1].matched ? std::stod(match[1]) : 0;
  seconds = hours * 3600 + std::stod(match[2]) * 60 + std::stod(match[3]) + std::stod(match[4]) / 1000.0;
  return true;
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

  if (const size_t bad = invalid_utf8_offset(content); bad != std::string::npos) {
    const int line = 1 + static_cast<int>(std::count(content.begin(), content.begin() + bad, '\n'));
    throw Error(ErrorKind::BadInput, "not UTF-8 (byte offset " + std::to_string(bad) + "); re-encode the file as UTF-8",
                {name, line});
  }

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
  static const std::regex timing(R"(^\s*(\S+)\s+-->\s+(\S+)(?:\s.*)?$)");
  static const std::regex markup("<[^>]*>");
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
    std::smatch match;
    if (timing_line >= block_end || !std::regex_match(lines[timing_line], match, timing))
      throw Error(ErrorKind::BadInput, "expected a timing line 'start --> end'", {name, line_number});
    Subtitle cue;
    cue.line = line_number;
    if (!parse_timestamp(match[1], vtt, cue.start))
      throw Error(ErrorKind::BadInput, "bad start timestamp '" + match[1].str() + "'", {name, line_number, "start"});
    if (!parse_timestamp(match[2], vtt, cue.end))
      throw Error(ErrorKind::BadInput, "bad end timestamp '" + match[2].str() + "'", {name, line_number, "end"});
    if (cue.end <= cue.start)
      throw Error(ErrorKind::BadInput, "cue ends at or before it starts", {name, line_number, "end"});
    for (size_t text_line = timing_line + 1; text_line < block_end; ++text_line) {
      // Markup such as <i> or VTT voice tags is not part of what was said.
      const std::string plain(trim(std::regex_replace(lines[text_line], markup, "")));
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
