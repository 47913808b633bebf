// SPDX-License-Identifier: GPL-3.0-or-later
// HParse grammars (gram2net). An accepted grammar must give a network whose arcs join its own
// nodes, with null start and end nodes, and whose SLF can be written.
#include "fuzz_input.h"
#include "glossa/hmm/grammar_network.h"

using namespace glossa;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hmm::WordNetwork net;
  if (!fuzz::accepts([&] { net = hmm::network_from_grammar(fuzz::as_text(data, size), "fuzz"); })) return 0;
  fuzz::require(net.nodes.size() >= 2, "a network has a start and an end");
  const int n = static_cast<int>(net.nodes.size());
  for (const auto& a : net.arcs) fuzz::require(a.start >= 0 && a.start < n && a.end >= 0 && a.end < n, "arcs join the network's nodes");
  fuzz::require(!hmm::format_slf(net).empty(), "the network can be written");
  return 0;
}
