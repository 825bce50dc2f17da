// PhysicalForm: what an object is made of as far as a hand is concerned. A hand grasps solids
// (containers, tools and machines are solids); liquids, powders and granules move with their vessel
// (Pour, Sprinkle) and pastes with a tool (Scoop, Spread).
// FormTable reads data/forms.json (schema data/schemas/forms.schema.json): a label takes the form of
// its longest ending with an entry (the whole label, else down to its head noun, also in the singular),
// else the table's default. The lookup is deterministic and offline.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace foonkb::task {

enum class PhysicalForm : uint8_t { Solid, Liquid, Powder, Granular, Paste };

std::string_view form_name(PhysicalForm form);                   // "solid", "liquid", ...
std::optional<PhysicalForm> parse_form(std::string_view name);  // nullopt for another word

// How a label got its form.
enum class FormSource : uint8_t {
  Entry,     // the whole label has an entry
  HeadNoun,  // a shorter ending of it has one ("peanut butter" -> "butter", "chocolate chips" -> "chip")
  Default,   // nothing matched
};

struct FormLookup {
  PhysicalForm form = PhysicalForm::Solid;
  FormSource source = FormSource::Default;
  std::string matched;  // the entry that decided; empty for the default
};

class FormTable {
 public:
  // Reads and schema-checks a forms file; errors name the file and the JSON path.
  static FormTable load(const std::filesystem::path& file);
  static FormTable parse(const nlohmann::json& document, const std::string& file);

  FormLookup lookup(std::string_view label) const;
  PhysicalForm form(std::string_view label) const { return lookup(label).form; }

 private:
  std::map<std::string, PhysicalForm, std::less<>> entries_;  // normalised label or ending -> form
  PhysicalForm default_form_ = PhysicalForm::Solid;
};

// The label with its last word in the singular ("chocolate chips" -> "chocolate chip", "berries" ->
// "berry", "tomatoes" -> "tomato"); words ending in ss, us or is stay ("molasses", "hummus").
std::string with_singular_head(std::string_view label);

// data/forms.json: $FOONKB_DATA_DIR/forms.json, else the source tree's data folder.
std::filesystem::path default_forms_path();

}  // namespace foonkb::task
