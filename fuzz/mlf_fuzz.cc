// HTK master label files (-I). Accepted MLFs must be written back in a form that reads the same,
// and looking a path up must not fail.
#include "fuzz_input.h"
#include "glossa/io/mlf.h"

using namespace glossa;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  io::Mlf mlf;
  if (!fuzz::accepts([&] { mlf = io::parse_mlf(fuzz::as_text(data, size), "input"); })) return 0;
  (void)mlf.find("/data/feat/utt_001.htk");
  const std::string once = io::format_mlf(mlf);
  io::Mlf again;
  fuzz::require(fuzz::accepts([&] { again = io::parse_mlf(once, "formatted"); }), "formatted MLF reads back");
  fuzz::require(io::format_mlf(again) == once, "MLF round trip");
  return 0;
}
