// measure: the clocks and counters every benchmark prints its figures from.
#pragma once

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace foonkb::bench {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// User + system time of this process, all threads: the figure that depends least on other load.
inline double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) / 1e6; };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

// The value at `fraction` (0.5: median, 1: maximum) of `values`, nearest rank; 0 when empty.
inline double percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const auto index = static_cast<size_t>(fraction * static_cast<double>(values.size() - 1) + 0.5);
  return values[std::min(index, values.size() - 1)];
}

// Peak resident memory of this process so far.
inline double peak_mebibytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

// Removes a database file with its WAL and shared-memory files, if they exist.
inline void remove_database(const std::filesystem::path& database) {
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(database.string() + suffix);
}

// `folder`/`name`.db with nothing left of it from an earlier run.
inline std::filesystem::path fresh_database(const std::filesystem::path& folder, const std::string& name) {
  std::filesystem::path path = folder / (name + ".db");
  remove_database(path);
  return path;
}

}  // namespace foonkb::bench
