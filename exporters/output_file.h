// Writing an export, a tree or a plan to files without ever leaving half of one behind: the text
// goes to a temporary file beside each target, which replaces the target only once it is complete.
// A command that also changes the database stages its files, commits the database, then renames
// them: when a file cannot be written, the database is left as it was.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace foonkb {

// Calls `write` with a stream to `path`; throws Error(Failed) naming the file when writing fails.
void write_output_file(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

// Files written under temporary names ("<target>.partial") that take their targets' names only on
// commit(); whatever is not committed is removed when the StagedFiles goes.
class StagedFiles {
 public:
  StagedFiles() = default;
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;
  ~StagedFiles();

  // Writes the temporary file of `path`; Error(Failed) naming `path` when that fails.
  void write(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);
  void write(const std::filesystem::path& path, const std::string& text);
  // Renames every temporary file to its target, in the order written; Error(Failed) naming the file.
  void commit();

 private:
  struct Staged {
    std::filesystem::path target, temporary;
  };
  std::vector<Staged> staged_;
};

}  // namespace foonkb
