// Lexicons (--lexicon): any bytes are a lexicon or a refusal; a lexicon it reads finds its words
// in English and Japanese subtitles, OCR slips and invalid UTF-8 among them, without failing.
#include <string>

#include "src/model/lexicon.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foonkb;
  fuzz::with_file(fuzz::text_of(data, size), ".json", [](const std::filesystem::path& file) {
    fuzz::refusal_allowed([&] {
      const Lexicon lexicon = Lexicon::load(file);
      for (const std::string subtitle : {"Chop the onions and fry them in the pan", "フライパンで牛肉を炒めます",
                                         "add the sauee", "\xED\xA0\x80 cut \xFF", ""}) {
        lexicon.actions(subtitle);
        lexicon.objects(subtitle);
      }
    });
  });
  return 0;
}
