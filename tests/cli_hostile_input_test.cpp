// Hostile input through the foonkb binary (issue 14): every refusal exits 2 naming the file and the
// line or JSON path, and leaves the database exactly as it was; a foreign SQLite file is refused
// before anything in it changes; a second writer waits for a busy universe, saying so, up to --wait.
#include <catch2/catch.hpp>

#include <sqlite3.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "tests/support/commands.h"
#include "tests/support/database_dump.h"
#include "tests/support/files.h"
#include "tests/support/scratch.h"

using namespace foonkb;
using test::contains;
using test::run_foonkb;

namespace {

const std::string kGood = "O1\tonion\t0\nS2\twhole\nM4\tcut\t0:01\t0:05\nO1\tonion\t0\nS5\tsliced\n//\n";

// One unit whose first object line carries `label` as its label.
std::string unit_labelled(const std::string& label) {
  return "O1\t" + label + "\t0\nM4\tcut\nO1\tonion\t0\nS5\tsliced\n//\n";
}

// A FOON JSON recipe of one unit whose output object has `state`.
std::string json_unit_with_state(const std::string& state) {
  return R"([{"input_nodes": [{"label": "onion"}], "motion_node": "cut", "output_nodes": [{"label": "onion", "states": [)" +
         state + "]}]}]";
}

// A recipe of one unit in the reference's JSON layout (foon-json) whose output object is `object`,
// the members after its id.
std::string reference_unit_with(const std::string& object) {
  return R"({"functional_units": [{"input_nodes": [{"object_id": 1, "object_label": "onion", "object_states": []}],
      "motion_node": {"motion_id": "4", "motion_label": "cut"}, "output_nodes": [{"object_id": 1, )" + object + "}]}]}";
}

struct Refusal {
  std::string file, bytes, where;  // `where`: what the message must name ("bad.txt:1", a JSON path)
};

// Each refused file exits 2 with `where` in the message and leaves the database as it was.
void check_refused(const std::filesystem::path& folder, const std::vector<Refusal>& refusals) {
  REQUIRE(run_foonkb(folder, "--db kb.db import " + test::write_file(folder / "good.txt", kGood).string()).exit_code == 0);
  const std::string before = test::database_dump(folder / "kb.db");
  for (const Refusal& refusal : refusals) {
    test::write_file(folder / refusal.file, refusal.bytes);
    const auto result = run_foonkb(folder, "--db kb.db import " + refusal.file);
    INFO(refusal.file << ": " << result.output);
    CHECK(result.exit_code == 2);
    CHECK(contains(result.output, refusal.where));
    CHECK(test::database_dump(folder / "kb.db") == before);
  }
}

}  // namespace

TEST_CASE("import refuses invalid UTF-8, NUL and control characters with the file and line") {
  const auto folder = test::scratch_folder("cli_hostile_text");
  check_refused(folder, {
      {"surrogate.txt", kGood + unit_labelled("br\xED\xA0\x80" "ad"), "surrogate.txt:7: the file is not UTF-8"},
      {"past_max.txt", unit_labelled("br\xF4\x90\x80\x80" "ad"), "past_max.txt:1: the file is not UTF-8"},
      {"overlong.txt", unit_labelled("br\xC0\xAF" "ad"), "overlong.txt:1: the file is not UTF-8"},
      {"overlong3.txt", unit_labelled("br\xE0\x80\xAF" "ad"), "overlong3.txt:1: the file is not UTF-8"},
      {"nul.txt", unit_labelled(std::string("br\0ad", 5)), "nul.txt:1: control character 0x00"},
      {"escape.txt", unit_labelled("br\x1B[31mad"), "escape.txt:1: control character 0x1B"},
      {"nul.json", json_unit_with_state(R"("sli\u0000ced")"), "nul.json: /0/output_nodes/0/states/0"},
      {"bell.json", json_unit_with_state(R"("sliced\u0007")"), "bell.json: /0/output_nodes/0/states/0"},
  });
}

TEST_CASE("import refuses numbers past the range and dataset ids that would wrap, naming where") {
  const auto folder = test::scratch_folder("cli_hostile_numbers");
  check_refused(folder, {
      {"overflow.json", R"([{"input_nodes": [{"label": "onion", "category_tag": 1e400}], "motion_node": "cut", "output_nodes": [{"label": "onion"}]}])",
       "overflow.json: /0/input_nodes/0/category_tag: JSON value refused: not a finite number: number overflow parsing '1e400'"},
      {"huge.json", R"([{"input_nodes": [{"label": "onion", "category_tag": 1e308}], "motion_node": "cut", "output_nodes": [{"label": "onion"}]}])",
       "huge.json: /0/input_nodes/0/category_tag: JSON value refused: the number"},
      {"object_id.txt", "O4294967297\tonion\t0\nM4\tcut\nO1\tonion\t0\n//\n", "object_id.txt:1: the id O4294967297 is out of range"},
      {"state_id.txt", "O1\tonion\t0\nS99999999999\twhole\nM4\tcut\nO1\tonion\t0\n//\n", "state_id.txt:2: the id S99999999999 is out of range"},
      {"deep.json", std::string(10000, '[') + std::string(10000, ']'), "deep.json: /0/0/0"},
  });
}

TEST_CASE("import refuses empty, blank and CR-only files instead of recording a recipe of no unit") {
  const auto folder = test::scratch_folder("cli_hostile_empty");
  check_refused(folder, {
      {"empty.txt", "", "empty.txt: no functional unit"},
      {"blank.txt", "\n  \n\t\n# a comment\n", "blank.txt: no functional unit"},
      {"empty.json", "[]", "empty.json: no functional unit"},
      {"units.json", R"({"units": []})", "units.json: no functional unit"},
      {"cr_only.txt", "O1\tonion\t0\rM4\tcut\rO1\tonion\t0\r//\r", "cr_only.txt:1: a carriage return without a line feed"},
  });
  const auto recipes = run_foonkb(folder, "--db kb.db recipes");
  CHECK(recipes.exit_code == 0);
  CHECK_FALSE(contains(recipes.output, "empty"));
}

TEST_CASE("import refuses labels that the FOON text export could not write back") {
  const auto folder = test::scratch_folder("cli_hostile_labels");
  check_refused(folder, {
      {"comma.json", json_unit_with_state(R"({"state": "mixed", "ingredients": ["salt, pepper"]})"),
       "comma.json: /0/output_nodes/0/states/0/ingredients/0: expected a label the FOON formats can hold, found a comma"},
      {"brace.json", json_unit_with_state(R"("sliced{x}")"), "brace.json: /0/output_nodes/0/states/0: expected a label"},
      {"bracket.json", json_unit_with_state(R"({"state": "on", "related": "plate] [x"})"),
       "bracket.json: /0/output_nodes/0/states/0/related: expected a label"},
      {"empty_state.json", json_unit_with_state(R"("")"), "empty_state.json: /0/output_nodes/0/states/0: expected a label the FOON formats can hold, found an empty label"},
      {"contains.json", json_unit_with_state(R"({"state": "contains", "related": "bowl"})"),
       "contains.json: /0/output_nodes/0/states/0/related"},
      {"long.txt", unit_labelled(std::string(2000, 'a')), "long.txt:1: object label: a label of 2000 bytes, longer than the limit of 1024"},
      {"long_line.txt", unit_labelled(std::string(70000, 'a')), "long_line.txt:1: a line of 70005 bytes, longer than the limit of 65536"},
  });
}

TEST_CASE("import refuses, in the reference's JSON layout, the labels its own JSON and the FOON text refuse") {
  const auto folder = test::scratch_folder("cli_hostile_reference_labels");
  const auto unit = [](const std::string& file) { return file + ": /functional_units/0/"; };
  const std::string hold = "expected a label the FOON formats can hold, found ";
  check_refused(folder, {
      {"ref_comma.json", reference_unit_with(R"("object_label": "bowl", "ingredients": ["salt, pepper"])"),
       unit("ref_comma.json") + "output_nodes/0/ingredients/0: " + hold + "a comma"},
      {"ref_brace.json", reference_unit_with(R"("object_label": "onion", "object_states": [{"state_id": 5, "state_label": "sliced{x}"}])"),
       unit("ref_brace.json") + "output_nodes/0/object_states/0/state_label: " + hold},
      {"ref_bracket.json",
       reference_unit_with(R"("object_label": "onion", "object_states": [{"state_id": 5, "state_label": "on", "relative_object": "plate] [x"}])"),
       unit("ref_bracket.json") + "output_nodes/0/object_states/0/relative_object: " + hold},
      {"ref_long.json", reference_unit_with(R"("object_label": ")" + std::string(2000, 'a') + "\""),
       unit("ref_long.json") + "output_nodes/0/object_label: " + hold + "a label of 2000 bytes, longer than the limit of 1024"},
      {"ref_tab.json", reference_unit_with(R"("object_label": "on\tion")"), unit("ref_tab.json") + "output_nodes/0/object_label: " + hold},
      {"ref_motion.json", R"({"functional_units": [{"input_nodes": [{"object_id": 1, "object_label": "onion"}],
          "motion_node": {"motion_id": "4", "motion_label": "cu\nt"}, "output_nodes": [{"object_id": 1, "object_label": "onion"}]}]})",
       unit("ref_motion.json") + "motion_node/motion_label: " + hold},
      {"ref_tag.json", reference_unit_with(R"("object_label": "onion", "category_tag": "a\tb")"),
       unit("ref_tag.json") + "output_nodes/0/category_tag: " + hold},
      {"ref_nul.json", reference_unit_with(R"("object_label": "oni\u0000on")"), "ref_nul.json: /functional_units/0/output_nodes/0/object_label"},
      {"ref_surrogate.json", reference_unit_with("\"object_label\": \"oni\xED\xA0\x80on\""), "ref_surrogate.json:"},
  });
}

TEST_CASE("a foreign SQLite file is refused before anything in it changes") {
  const auto folder = test::scratch_folder("cli_hostile_foreign_db");
  const auto file = folder / "other.db";
  sqlite3* raw = nullptr;
  REQUIRE(sqlite3_open(file.c_str(), &raw) == SQLITE_OK);
  REQUIRE(sqlite3_exec(raw, "CREATE TABLE contacts(name TEXT); INSERT INTO contacts VALUES ('ada');", nullptr, nullptr, nullptr) == SQLITE_OK);
  sqlite3_close(raw);
  const std::string before = test::read_file(file);
  for (const std::string command : {"stats", "import good.txt", "recipes"}) {
    test::write_file(folder / "good.txt", kGood);
    const auto result = run_foonkb(folder, "--db other.db " + command);
    INFO(command << ": " << result.output);
    CHECK(result.exit_code == 2);
    CHECK(contains(result.output, "other.db: not a foonkb database"));
    CHECK(test::read_file(file) == before);  // the journal mode byte too: not switched to WAL
    CHECK_FALSE(std::filesystem::exists(folder / "other.db-wal"));
  }
}

TEST_CASE("a second writer waits for the busy universe, saying so, up to --wait") {
  const auto folder = test::scratch_folder("cli_hostile_busy");
  test::write_file(folder / "good.txt", kGood);
  test::write_file(folder / "more.txt", unit_labelled("leek"));
  REQUIRE(run_foonkb(folder, "--db kb.db import good.txt").exit_code == 0);
  const std::string before = test::database_dump(folder / "kb.db");
  // The test holds the write lock as a long import would.
  sqlite3* writer = nullptr;
  REQUIRE(sqlite3_open((folder / "kb.db").c_str(), &writer) == SQLITE_OK);
  REQUIRE(sqlite3_exec(writer, "BEGIN IMMEDIATE;", nullptr, nullptr, nullptr) == SQLITE_OK);

  const auto started = std::chrono::steady_clock::now();
  const auto gave_up = run_foonkb(folder, "--db kb.db --wait 1 import more.txt");
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  INFO(gave_up.output);
  CHECK(gave_up.exit_code == 4);
  CHECK(contains(gave_up.output, "is busy (another process is writing it): waiting up to 1 s"));
  CHECK(contains(gave_up.output, "stayed busy"));
  CHECK(waited >= 1.0);
  CHECK(waited < 8.0);

  // Released while the second writer waits: it goes on and merges.
  std::thread release([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    sqlite3_exec(writer, "COMMIT;", nullptr, nullptr, nullptr);
  });
  const auto waited_for = run_foonkb(folder, "--db kb.db --wait 30 import more.txt");
  release.join();
  sqlite3_close(writer);
  INFO(waited_for.output);
  CHECK(waited_for.exit_code == 0);
  CHECK(contains(waited_for.output, "waiting up to 30 s"));
  CHECK(test::database_dump(folder / "kb.db") != before);
}

TEST_CASE("a file past the size limit is refused before it is read") {
  const auto folder = test::scratch_folder("cli_hostile_file_size");
  REQUIRE(run_foonkb(folder, "--db kb.db import " + test::write_file(folder / "good.txt", kGood).string()).exit_code == 0);
  const std::string before = test::database_dump(folder / "kb.db");
  test::write_file(folder / "huge.txt", kGood);
  std::filesystem::resize_file(folder / "huge.txt", (256u << 20) + 1);  // sparse: no 256 MiB written
  const auto result = run_foonkb(folder, "--db kb.db import huge.txt");
  INFO(result.output);
  CHECK(result.exit_code == 2);
  CHECK(contains(result.output, "huge.txt: the recipe file has 268435457 bytes, more than the limit of 268435456"));
  CHECK(test::database_dump(folder / "kb.db") == before);
}
