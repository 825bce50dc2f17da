#include "importers/recipe_reader.h"

#include <fstream>
#include <sstream>

#include "importers/foon_json.h"
#include "importers/foon_text.h"
#include "src/model/content_hash.h"
#include "src/model/error.h"

namespace foonkb {

void name_file_source(Source& source, std::string kind, const std::filesystem::path& path, std::string_view bytes) {
  source.kind = std::move(kind);
  source.name = path.stem().string();
  source.path = path.string();
  source.content_hash = content_hash(bytes);
}

std::string read_file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorKind::Failed, "cannot open the file", {path.string()});
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) throw Error(ErrorKind::Failed, "cannot read the file", {path.string()});
  return std::move(bytes).str();
}

ReadResult read_recipe_file(const std::filesystem::path& path, const ReadOptions& options) {
  const std::string extension = path.extension().string();
  if (extension == ".txt") return read_foon_text(path, options);
  if (extension == ".json") return read_foon_json(path, options);
  throw Error(ErrorKind::BadInput, "unknown recipe format '" + extension + "': expected a .txt (FOON text) or .json (FOON JSON) file",
              {path.string()});
}

}  // namespace foonkb
