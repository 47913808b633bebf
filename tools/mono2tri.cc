// SPDX-License-Identifier: GPL-3.0-or-later
// mono2tri — monophone labels to triphone labels, and the triphone lists (HLEd's TC).
//
// In:  an MLF of monophone labels; optionally an HLEd edit script (--led) to apply instead of
//      the built-in expansion: TC, WB, NB, ME, DE, RE, ... exactly as HLEd applies them.
// Out: -i MLF of triphone labels "a-b+c" with the same times; -l the list of models the
//      labels use (sorted); --full-list every triphone of the phones in --phones, for HHEd's AU.
//      Context-independent phones (--ci, default sil,sp) keep their names and are context for
//      their neighbours; skip phones (--skip, default sp) are looked through; ends of an
//      utterance give biphones (HTS's convention). -n writes, as HLEd -n does, every label name
//      the output uses, in the order they first appear.
//
// Example:
//   mono2tri -i tri.mlf -l triphones --phones monophones --full-list fulllist mono.mlf
#include <algorithm>
#include <optional>
#include <set>

#include "cli/cli.h"
#include "glossa/hmm/model_set.h"
#include "glossa/io/mlf.h"
#include "glossa/tree/context.h"
#include "glossa/tree/hled_editor.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace {

using namespace glossa;

std::set<std::string> names(const std::string& csv) {
  std::set<std::string> s;
  for (auto f : split_on(csv, ','))
    if (!f.empty()) s.emplace(f);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  std::string in, out_mlf, list, new_list, phones, full, led, ci = "sil,sp", skip = "sp";
  bool echo = false;
  CLI::App app{
      "Monophone labels to triphone labels and lists (HLEd TC).\n"
      "Usage: mono2tri -i OUT.mlf [--led EDIT.led] [-l LIST] [-n LIST] [--phones P --full-list FULL] IN.mlf",
      "mono2tri"};
  app.add_option("IN", in, "monophone MLF")->required()->type_name("MLF");
  app.add_option("-i", out_mlf, "triphone MLF to write")->required()->type_name("MLF");
  app.add_option("--led", led, "HLEd edit script to apply instead of the built-in expansion")->type_name("FILE");
  app.add_option("-l", list, "write the sorted list of models the labels use")->type_name("FILE");
  app.add_option("-n", new_list, "write the label names in the order they first appear (HLEd -n)")->type_name("FILE");
  app.add_option("--phones", phones, "monophone list for --full-list")->type_name("FILE");
  app.add_option("--full-list", full, "write every triphone of --phones")->type_name("FILE");
  app.add_option("--ci", ci, "context-independent phones, comma-separated")->capture_default_str();
  app.add_option("--skip", skip, "phones context looks through, comma-separated")->capture_default_str();
  app.add_flag("-A", echo, "echo the command line to stderr");
  return cli::run(app, argc, argv, [&] {
    if (echo) cli::echo_command_line(argc, argv);
    if (full.empty() != phones.empty()) throw CLI::ValidationError("--full-list", "--full-list and --phones go together");
    tree::ContextOptions opt{names(ci), names(skip)};
    std::optional<tree::HledScript> script;
    if (!led.empty()) script = tree::read_hled_script(led);
    io::Mlf mlf = io::read_mlf(in);
    std::set<std::string> used;
    std::vector<std::string> first_seen;
    for (auto& e : mlf.entries) {
      try {
        e.labels = script ? tree::apply_hled(*script, std::move(e.labels)) : tree::expand_triphones(e.labels, opt);
      } catch (const Error& err) {
        throw Error(in, e.pattern, err.what());
      }
      for (const auto& l : e.labels)
        if (used.insert(l.name).second) first_seen.push_back(l.name);
    }
    io::write_mlf(out_mlf, mlf);
    if (!new_list.empty()) {
      std::string text;
      for (const auto& n : first_seen) text += n + "\n";
      write_file(new_list, text);
    }
    if (!list.empty()) {
      std::string text;
      for (const auto& n : used) text += n + "\n";
      write_file(list, text);
    }
    if (!full.empty()) {
      std::vector<std::string> ph;
      for (const auto& e : hmm::read_hmm_list(phones)) ph.push_back(e.logical);
      std::set<std::string> all(used.begin(), used.end());
      for (auto& t : tree::all_triphones(ph, opt)) all.insert(t);
      std::string text;
      for (const auto& n : all) text += n + "\n";
      write_file(full, text);
    }
    std::fprintf(stderr, "mono2tri: %zu utterances, %zu models used\n", mlf.entries.size(), used.size());
    return 0;
  });
}
