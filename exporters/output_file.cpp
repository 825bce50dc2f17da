#include "exporters/output_file.h"

#include <fstream>
#include <system_error>

#include "src/model/error.h"

namespace foonkb {

void write_output_file(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  std::filesystem::path temporary = path;
  temporary += ".partial";
  const Location where{.file = path.string()};
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(ErrorKind::Failed, "cannot write the file", where);
    try {
      write(out);
    } catch (...) {
      out.close();
      std::filesystem::remove(temporary);
      throw;
    }
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(temporary);
      throw Error(ErrorKind::Failed, "writing the file failed", where);
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary);
    throw Error(ErrorKind::Failed, "cannot replace the file: " + error.message(), where);
  }
}

}  // namespace foonkb
