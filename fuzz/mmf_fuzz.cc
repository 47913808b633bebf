// HTK master macro files (-H): every program that reads models. An accepted MMF must pass the
// model set's own consistency check and write back in a form that reads the same.
#include "fuzz_input.h"
#include "glossa/hmm/mmf.h"

using namespace glossa;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hmm::ModelSet set;
  if (!fuzz::accepts([&] {
        hmm::parse_mmf(fuzz::as_text(data, size), "input", set);
        set.check();
      }))
    return 0;
  const std::string once = hmm::format_mmf(set);
  hmm::ModelSet again;
  fuzz::require(fuzz::accepts([&] { hmm::parse_mmf(once, "formatted", again); }), "formatted MMF reads back");
  fuzz::require(hmm::format_mmf(again) == once, "MMF round trip");
  return 0;
}
