// HTS/SPTK delta window files (mlpg -d, ema2feat). Accepted windows write back the same.
#include "fuzz_input.h"
#include "glossa/io/window.h"

using namespace glossa;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  io::Window w;
  if (!fuzz::accepts([&] { w = io::parse_window(fuzz::as_text(data, size), "input"); })) return 0;
  const std::string once = io::format_window(w);
  io::Window again;
  fuzz::require(fuzz::accepts([&] { again = io::parse_window(once, "formatted"); }), "formatted window reads back");
  fuzz::require(io::format_window(again) == once, "window round trip");
  return 0;
}
