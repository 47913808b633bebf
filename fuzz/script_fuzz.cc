// SPDX-License-Identifier: GPL-3.0-or-later
// HTK script files (-S), in the three column modes the programs ask for.
#include "fuzz_input.h"
#include "glossa/io/script.h"

using namespace glossa;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto text = fuzz::as_text(data, size);
  for (auto columns : {io::ScriptColumns::one, io::ScriptColumns::two, io::ScriptColumns::either})
    fuzz::accepts([&] {
      for (const auto& e : io::parse_script(text, "input", columns))
        fuzz::require(!e.in.empty() && e.line > 0, "script entries name a file and a line");
    });
  return 0;
}
