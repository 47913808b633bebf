// SPDX-License-Identifier: GPL-3.0-or-later
// bigram2net — a word network (HTK's SLF) from a back-off bigram or a word list (HTK's HBuild).
//
// In:  WORDLIST, the words the network may hold (one per line, the first field: an HTK
//      dictionary serves); with -n, an ARPA back-off bigram (lab2bigram, HLStats -b -o, or any
//      bigram in ARPA text).
// Out: NET, the network HBuild writes: with -n, the bigram's words around a null back-off
//      node (HBuild -n); without, a loop over the words, each entered with probability
//      1 / (number of words), between null start and end nodes (or the -t words).
//
// Example:
//   bigram2net -n bigram wordlist bgnet
#include "cli/cli.h"
#include "glossa/hmm/word_network.h"
#include "glossa/io/text_lines.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"

using namespace glossa;

int main(int argc, char** argv) {
  std::string words_file, net_file, bigram;
  std::vector<std::string> ends, brackets;
  hmm::BigramNetworkOptions o;
  bool echo = false;
  CLI::App app{
      "A word network (SLF) from a back-off bigram or a word list (HTK's HBuild).\n"
      "Usage: bigram2net [-n BIGRAM] [-s ENTER EXIT] [-t START END] WORDLIST NET",
      "bigram2net"};
  app.add_option("WORDLIST", words_file, "the words, one per line")->required()->type_name("FILE");
  app.add_option("NET", net_file, "the network to write (SLF)")->required()->type_name("FILE");
  app.add_option("-n", bigram, "back-off bigram (ARPA) to make the network of")->type_name("FILE");
  app.add_option("-s", ends, "the bigram's start and end words (default !ENTER !EXIT)")->expected(2)->type_name("ENTER EXIT");
  app.add_option("-t", brackets, "a word loop's start and end words (default null nodes)")->expected(2)->type_name("START END");
  app.add_option("-u", o.unknown, "the bigram's unknown word")->capture_default_str();
  app.add_flag("-z", o.drop_unknown, "leave the unknown word and its bigrams out");
  app.add_flag("-A", echo, "echo the command line to stderr");
  return cli::run(app, argc, argv, [&] {
    if (echo) cli::echo_command_line(argc, argv);
    if (!ends.empty()) o.enter = ends[0], o.exit = ends[1];
    if (!bigram.empty() && !brackets.empty()) throw CLI::ValidationError("-t", "-t is for a word loop, not with -n");
    std::vector<std::string> words;
    io::TextLines lines = io::TextLines::read(words_file);
    while (lines.next()) words.emplace_back(lines[0]);
    if (words.empty()) throw Error(words_file, "", "no words");
    hmm::WordNetwork net;
    if (bigram.empty()) {
      net = hmm::word_loop(words, brackets.empty() ? "" : brackets[0], brackets.empty() ? "" : brackets[1]);
    } else {
      const hmm::BackoffBigram lm = hmm::read_arpa_bigram(bigram);
      try {
        net = hmm::network_from_bigram(lm, words, o);
      } catch (const Error& e) {
        throw Error(bigram, "", e.what());
      }
    }
    write_file(net_file, hmm::format_slf(net));
    std::fprintf(stderr, "bigram2net: %zu nodes, %zu arcs\n", net.nodes.size(), net.arcs.size());
    return 0;
  });
}
