// SPDX-License-Identifier: GPL-3.0-or-later
// gram2net — a word network (HTK's SLF) from a grammar in HTK's notation (HTK's HParse).
//
// In:  GRAMMAR, `$variable = expression ;` definitions, then the main expression in
//      parentheses: words, alternatives (|), optional [ ], zero or more { }, one or more < >.
// Out: NET, HParse's lattice of it, byte for byte: null nodes at the start and the end and
//      wherever alternatives share their successors; with -l, each arc out of a node with the
//      log of one over their number.
//
// Example:
//   gram2net gram wdnet
#include "cli/cli.h"
#include "glossa/hmm/grammar_network.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"

using namespace glossa;

int main(int argc, char** argv) {
  std::string grammar, net_file;
  bool lm = false, echo = false;
  int trace = 0;
  CLI::App app{
      "A word network (SLF) from a grammar in HTK's notation (HTK's HParse).\n"
      "Usage: gram2net [-l] GRAMMAR NET",
      "gram2net"};
  app.add_option("GRAMMAR", grammar, "the grammar (HParse's notation)")->required()->type_name("FILE");
  app.add_option("NET", net_file, "the network to write (SLF)")->required()->type_name("FILE");
  app.add_flag("-l", lm, "write each arc's log probability (l=), as HParse -l");
  app.add_flag("-A", echo, "echo the command line to stderr");
  app.add_option("-T", trace, "trace level: 1 = the network's size (HParse's -T 1 lines)")->capture_default_str();
  return cli::run(app, argc, argv, [&] {
    if (echo) cli::echo_command_line(argc, argv);
    const hmm::WordNetwork net = hmm::network_from_grammar(read_file(grammar), grammar);
    if (trace > 0) std::fprintf(stderr, "gram2net: network with %zu nodes and %zu links\n", net.nodes.size(), net.arcs.size());
    write_file(net_file, hmm::format_slf(net, !lm));
    return 0;
  });
}
