#include "exporters/output_file.h"

#include <fstream>
#include <system_error>

#include "src/model/error.h"

namespace foonkb {

void write_output_file(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  StagedFiles files;
  files.write(path, write);
  files.commit();
}

StagedFiles::~StagedFiles() {
  std::error_code ignored;
  for (const Staged& file : staged_) std::filesystem::remove(file.temporary, ignored);
}

void StagedFiles::write(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  std::filesystem::path temporary = path;
  temporary += ".partial";
  const Location where{.file = path.string()};
  std::error_code ignored;
  // What would make the rename fail is found now, before a database is committed on the strength of it.
  if (std::filesystem::is_directory(path, ignored)) throw Error(ErrorKind::Failed, "cannot write the file: a folder is in its place", where);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(ErrorKind::Failed, "cannot write the file", where);
    try {
      write(out);
    } catch (...) {
      out.close();
      std::filesystem::remove(temporary, ignored);
      throw;
    }
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(temporary, ignored);
      throw Error(ErrorKind::Failed, "writing the file failed", where);
    }
  }
  staged_.push_back({path, temporary});
}

void StagedFiles::write(const std::filesystem::path& path, const std::string& text) {
  write(path, [&](std::ostream& out) { out << text; });
}

void StagedFiles::commit() {
  while (!staged_.empty()) {
    const Staged file = staged_.front();
    std::error_code error;
    std::filesystem::rename(file.temporary, file.target, error);
    if (error) throw Error(ErrorKind::Failed, "cannot replace the file: " + error.message(), {.file = file.target.string()});
    staged_.erase(staged_.begin());
  }
}

}  // namespace foonkb
