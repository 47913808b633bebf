// SPDX-License-Identifier: GPL-3.0-or-later
// lab2bigram — a back-off bigram from label files (HTK's HLStats -b -o).
//
// In:  LIST, the labels (an HMM list: its logical names are the vocabulary), and the
//      transcriptions: MLFs (every entry) or label files.
// Out: -b FILE, the ARPA back-off bigram HLStats -b -o writes: every transcription from the
//      start label to the end label (-s; !ENTER, !EXIT), counts above -t discounted by 0.5, the
//      rest to the unigrams (floored at -u) through each word's back-off weight. HBuild -n and
//      bigram2net make a network of it.
//
// Example:
//   lab2bigram -b bigram monolist mono.mlf && bigram2net -n bigram wordlist bgnet
#include "cli/cli.h"
#include "glossa/hmm/backoff_bigram.h"
#include "glossa/hmm/model_set.h"
#include "glossa/io/mlf.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"

using namespace glossa;

int main(int argc, char** argv) {
  std::string list, out;
  std::vector<std::string> inputs, ends;
  hmm::BigramOptions o;
  bool echo = false;
  CLI::App app{
      "A back-off bigram from label files (HTK's HLStats -b -o).\n"
      "Usage: lab2bigram -b BIGRAM [-s ENTER EXIT] [-t N] [-u F] LIST LABELS.mlf|FILE.lab...",
      "lab2bigram"};
  app.add_option("LIST", list, "the labels (HMM list)")->required()->type_name("LIST");
  app.add_option("LABELS", inputs, "transcriptions: MLFs or label files")->required()->type_name("FILE");
  app.add_option("-b", out, "the ARPA bigram to write")->required()->type_name("FILE");
  app.add_option("-s", ends, "the start and end labels (default !ENTER !EXIT)")->expected(2)->type_name("ENTER EXIT");
  app.add_option("-t", o.threshold, "bigrams seen this often or less are left to the back-off")
      ->capture_default_str()
      ->check(CLI::Range(0, 100));
  app.add_option("-u", o.unigram_floor, "the least count of a unigram")->capture_default_str()->check(CLI::Range(0.0f, 1000.0f));
  app.add_option("--discount", o.discount, "subtracted from each bigram's count (HLStats' DISCOUNT)")
      ->capture_default_str()
      ->check(CLI::Range(0.0f, 1.0f));
  app.add_flag("-A", echo, "echo the command line to stderr");
  return cli::run(app, argc, argv, [&] {
    if (echo) cli::echo_command_line(argc, argv);
    if (!ends.empty()) o.enter = ends[0], o.exit = ends[1];
    std::vector<std::string> vocabulary;
    for (const auto& e : hmm::read_hmm_list(list)) vocabulary.push_back(e.logical);
    std::vector<io::Labels> transcriptions;
    for (const auto& f : inputs) {
      const std::string text = read_file(f);
      if (io::is_mlf_text(text)) {
        for (auto& e : io::parse_mlf(text, f).entries) transcriptions.push_back(std::move(e.labels));
      } else {
        transcriptions.push_back(io::parse_htk_labels(text, f));
      }
    }
    for (std::size_t i = 0; i < transcriptions.size(); ++i)
      if (transcriptions[i].empty()) cli::warn("lab2bigram", "transcription " + std::to_string(i + 1) + " is empty; not counted");
    const hmm::BackoffBigram lm = hmm::estimate_backoff_bigram(vocabulary, transcriptions, o);
    write_file(out, hmm::format_arpa_bigram(lm));
    std::fprintf(stderr, "lab2bigram: %zu transcriptions, %zu words, %zu bigrams\n", transcriptions.size(), lm.words.size(),
                 lm.bigram_count());
    return 0;
  });
}
