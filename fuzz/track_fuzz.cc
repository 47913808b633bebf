// SPDX-License-Identifier: GPL-3.0-or-later
// EMA tracks as ema2feat reads them, one target per format (GLOSSA_FUZZ_TRACK names it:
// est, txy, csv, mat). An accepted track has whole frames, named channels and a positive rate.
#include <cmath>

#include "fuzz_input.h"
#include "glossa/io/track_format.h"

using namespace glossa;

static bool track_is_consistent(const io::Track& t) {
  return !t.names.empty() && t.data.size() % t.names.size() == 0 && std::isfinite(t.rate) && t.rate > 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string format = GLOSSA_FUZZ_TRACK;
  const std::string path = fuzz::as_file(data, size, "." + format);
  io::Track track;
  if (!fuzz::accepts([&] { track = io::read_track(path, io::track_format_from_name(format)); })) return 0;
  fuzz::require(track_is_consistent(track), "track shape");
  return 0;
}
