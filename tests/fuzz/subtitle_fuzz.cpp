// SRT and WebVTT: the first byte chooses the format (odd: VTT), the rest is the file. It is read
// from a file, as the reader only reads files.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "importers/video/subtitle.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("foonkb_fuzz_" + std::to_string(getpid()) + ((data[0] & 1) ? ".vtt" : ".srt"));
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  foonkb::fuzz::refusal_allowed([&] { foonkb::video::read_subtitle_file(file); });
  std::filesystem::remove(file);
  return 0;
}
