#include "importers/recipe_reader.h"

#include "importers/foon_json.h"
#include "importers/foon_text.h"
#include "src/model/content_hash.h"
#include "src/model/error.h"
#include "src/model/input_file.h"

namespace foonkb {

ReadResult read_recipe_with(ParseRecipe parse, std::string kind, const std::filesystem::path& path,
                            const ReadOptions& options) {
  const std::string bytes = read_file(path, "recipe file");
  ReadResult result = parse(bytes, path.string(), options);
  // A recipe of no unit would be recorded as a source with nothing in it.
  if (result.recipe.units.empty())
    throw Error(ErrorKind::BadInput,
                result.skipped_units.empty()
                    ? "no functional unit: the file is empty or holds only blank lines and comments"
                    : "no functional unit left: all " + std::to_string(result.skipped_units.size()) +
                          " were left out (first: " + result.skipped_units.front() + ")",
                {path.string()});
  Source& source = result.recipe.source;
  source.kind = std::move(kind);
  source.name = path.stem().string();
  source.path = path.string();
  source.content_hash = content_hash(bytes);
  return result;
}

ReadResult read_recipe_file(const std::filesystem::path& path, const ReadOptions& options) {
  const std::string extension = path.extension().string();
  if (extension == ".txt") return read_foon_text(path, options);
  if (extension == ".json") return read_foon_json(path, options);
  throw Error(ErrorKind::BadInput, "unknown recipe format '" + extension + "': expected a .txt (FOON text) or .json (FOON JSON) file",
              {path.string()});
}

}  // namespace foonkb
