// HTK label files (lab2htk's output; hmminit/hmmrest/hmmalign's input). Accepted labels must
// be written back in a form that reads the same.
#include "fuzz_input.h"
#include "glossa/io/label.h"

using namespace glossa;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  io::Labels labels;
  if (!fuzz::accepts([&] { labels = io::parse_htk_labels(fuzz::as_text(data, size), "input"); })) return 0;
  const std::string once = io::format_htk_labels(labels);
  io::Labels again;
  fuzz::require(fuzz::accepts([&] { again = io::parse_htk_labels(once, "formatted"); }),
                "formatted labels read back");
  fuzz::require(io::format_htk_labels(again) == once, "label round trip");
  return 0;
}
