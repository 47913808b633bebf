// SPDX-License-Identifier: GPL-3.0-or-later
// HTK parameter files (ema2feat's output, hmminit/hmmrest/mlpg/hmmalign's input), both byte
// orders. Accepted files must survive encode -> decode with the same frames.
#include <cmath>

#include "fuzz_input.h"
#include "glossa/io/htk_param.h"

using namespace glossa;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  for (auto order : {io::ByteOrder::big, io::ByteOrder::little}) {
    io::ParamFile file;
    if (!fuzz::accepts([&] { file = io::decode_param_file(fuzz::as_text(data, size), "input", {order}); })) continue;
    fuzz::require(file.dim > 0 && file.data.size() % static_cast<std::size_t>(file.dim) == 0, "whole frames");
    // A compressed file may hold frames too wide to be written uncompressed: the writer refuses.
    std::string once;
    if (!fuzz::accepts([&] { once = io::encode_param_file(file, {order, true}); })) continue;
    const io::ParamFile again = io::decode_param_file(once, "re-encoded", {order});
    // The kind may change (HTK reads IREFC's int16 as LPREFC floats); the frames may not.
    fuzz::require(again.dim == file.dim && again.sample_period == file.sample_period, "shape survives");
    // Equal as numbers: -0 comes back as +0 from the int16 kinds, which have no negative zero.
    bool same = again.data.size() == file.data.size();
    for (std::size_t i = 0; same && i < file.data.size(); ++i)
      same = again.data[i] == file.data[i] || (std::isnan(again.data[i]) && std::isnan(file.data[i]));
    fuzz::require(same, "values survive encode -> decode");
  }
  return 0;
}
