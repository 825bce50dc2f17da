// SRT and WebVTT: the first byte chooses the format (odd: VTT), the rest is the file. It is read
// from a file, as the reader only reads files.
#include "importers/video/subtitle.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view file = foonkb::fuzz::text_of(data + 1, size - 1);
  foonkb::fuzz::with_file(file, (data[0] & 1) ? ".vtt" : ".srt", [](const std::filesystem::path& path) {
    foonkb::fuzz::refusal_allowed([&] { foonkb::video::read_subtitle_file(path); });
  });
  return 0;
}
