// SPDX-License-Identifier: GPL-3.0-or-later
// hmmdecode — recognition (HVite): each utterance's best word sequence through a word network.
//
// In:  acoustic models (-H), a word network (-w, SLF: bigram2net, gram2net, HBuild, HParse),
//      a dictionary (DICT) spelling its words in the models of the HMM list (HMMLIST), and
//      feature files (-S or after the list).
// Out: the recognised words, one MLF (-i) or a label file per utterance (-l DIR), with times
//      and scores as HVite writes them (-o to format them), or with -f and -m the states and
//      models of each word.
//
// Example:
//   hmmdecode -H hmmdefs -S test.scp -i rec.mlf -w bgnet -p -10 -s 5 -t 150 dict monolist
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <thread>

#include "cli/cli.h"
#include "glossa/hmm/dictionary.h"
#include "glossa/hmm/mmf.h"
#include "glossa/hmm/recogniser.h"
#include "glossa/hmm/recognition_labels.h"
#include "glossa/io/htk_config.h"
#include "glossa/io/script.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace {

using namespace glossa;
using namespace glossa::hmm;

struct Options {
  std::vector<std::string> mmfs, configs, feats, nbest;
  std::vector<double> beam;
  std::string dict, hmmlist, script, net, out_mlf, out_dir, out_ext = "rec", output, lattice_ext;
  hmm::RecogniserOptions rec;
  bool echo = false;
  int trace = 0, threads = 1;
};

// One utterance's recognition, or what went wrong with it.
struct Outcome {
  std::exception_ptr failure;
  std::optional<Recognition> result;
  std::size_t frames = 0;
  long long period = 0;
};

int run(Options& o, int argc, char** argv) {
  if (o.echo) cli::echo_command_line(argc, argv);
  if (o.net.empty()) throw CLI::ValidationError("-w", "give the word network (-w NET)");
  if (!o.beam.empty()) {
    const std::vector<double>& v = o.beam;
    if ((v.size() != 1 && v.size() != 3) || *std::min_element(v.begin(), v.end()) < 0)
      throw CLI::ValidationError("-t", "-t f or -t f i l: non-negative numbers");
    o.rec.beam = v[0];
    if (v.size() == 3) o.rec.beam_inc = v[1], o.rec.beam_limit = v[2];
  }
  int transcriptions = 1;  // -n i N: the N best
  if (!o.nbest.empty()) {
    const auto i = parse_int(o.nbest[0]);
    const auto n = o.nbest.size() > 1 ? parse_int(o.nbest[1]) : std::optional<long long>(1);
    if (o.nbest.size() > 2 || !i || *i < 2 || *i > 1024 || !n || *n < 1 || *n > 10000)
      throw CLI::ValidationError("-n", "-n i [N]: i tokens (2 to 1024), the N best (1 to 10000)");
    o.rec.tokens = static_cast<int>(*i);
    transcriptions = static_cast<int>(*n);
    if (o.rec.states || o.rec.models)
      throw CLI::ValidationError("-n", "-n with -f or -m: alignments of several tokens are not kept (as in HVite)");
  }
  if (!o.lattice_ext.empty() && o.rec.tokens < 2) throw CLI::ValidationError("-z", "lattices (-z) come from several tokens: give -n too");
  if (const char c = unknown_output_option(o.output))
    throw CLI::ValidationError("-o", std::string("'") + c + "' is not one of HVite's output options (N, C, S, T, W, M, X)");
  const TranscriptionOptions form{o.rec.states, o.rec.models, o.output};
  const auto cfg = io::read_htk_configs(o.configs);
  const auto natural = cfg.get_bool("NATURALREADORDER");
  const io::ByteOrder order = natural && *natural ? io::native_order() : io::ByteOrder::big;
  ModelSet set = read_mmfs(o.mmfs);
  set.require_positive_variances("recognition");
  const std::vector<HmmListEntry> names = read_hmm_list(o.hmmlist);
  ModelList list(set, names);
  const Dictionary dict = read_dictionary(o.dict);
  const WordNetwork net = read_slf(o.net);
  // HNet's context expansion, as HVite's configuration asks for it
  const PhoneContexts contexts(names);
  const ContextExpansion expansion = choose_context_expansion(cfg.get_bool("FORCECXTEXP").value_or(false),
                                                              cfg.get_bool("ALLOWXWRDEXP").value_or(false), dict, list, contexts);
  const Recogniser recogniser(set, list, net, dict, o.net, expansion, &contexts);
  if (o.trace > 0)
    std::fprintf(stderr, "hmmdecode: network of %zu nodes, %zu arcs: %zu nodes, %zu links\n", net.nodes.size(), net.arcs.size(),
                 recogniser.nodes(), recogniser.links());
  std::vector<std::string> feats = o.feats;
  if (!o.script.empty())
    for (const auto& e : io::read_script(o.script, io::ScriptColumns::one)) feats.push_back(e.in);
  if (feats.empty()) throw CLI::ValidationError("-S", "no feature files: give -S or files after the HMM list");

  cli::Batch batch("hmmdecode");
  std::string mlf = "#!MLF!#\n";
  double seconds = 0;
  const auto t0 = std::chrono::steady_clock::now();
  // the utterances recognised by -j threads, each on its own; written in their order
  std::vector<Outcome> outcomes(feats.size());
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t u; (u = next.fetch_add(1)) < feats.size();) try {
        io::ParamFile p = io::read_param_file(feats[u], {order});
        check_features(p, set, feats[u]);
        outcomes[u].frames = p.frames();
        outcomes[u].period = p.sample_period;
        outcomes[u].result = recogniser.recognise(p, o.rec);
      } catch (...) {
        outcomes[u].failure = std::current_exception();
      }
  };
  {
    std::vector<std::thread> pool;
    for (int j = 1; j < std::min<int>(o.threads, static_cast<int>(feats.size())); ++j) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
  }
  for (std::size_t u = 0; u < feats.size(); ++u)
    batch.item([&] {
      const std::string& f = feats[u];
      if (outcomes[u].failure) std::rethrow_exception(outcomes[u].failure);
      const std::optional<Recognition>& r = outcomes[u].result;
      struct {
        std::size_t frames() const { return n; }
        std::size_t n;
        long long sample_period;
      } p{outcomes[u].frames, outcomes[u].period};
      if (!r) throw Error(f, "", "no token reached the end of the network" + std::string(o.rec.beam > 0 ? " within the beam" : ""));
      std::string labels;
      if (r->lattice) {  // the N best from the lattice (only the best when lattices are written)
        const auto paths = best_paths(*r->lattice, o.lattice_ext.empty() ? transcriptions : 1);
        for (std::size_t a = 0; a < paths.size(); ++a) {
          Recognition one;
          for (const LatticeWord& w : paths[a]) one.words.push_back({w.word, w.output, w.start, w.end, w.score, 0, {}});
          labels += (a > 0 ? "///\n" : "") + recognition_labels(one, p.sample_period, form);
        }
      } else {
        labels = recognition_labels(*r, p.sample_period, form);
      }
      if (o.trace > 0) {
        std::string words;
        for (const RecognisedWord& w : r->words) words += w.word + " ";
        std::fprintf(stderr, "hmmdecode: %s: %s ==  [%zu frames] %.4f [LM=%.1f] (Act=%.1f)\n", f.c_str(), words.c_str(), p.frames(),
                     r->log_likelihood / static_cast<double>(p.frames()), r->lm * o.rec.lm_scale, r->active);
      }
      seconds += static_cast<double>(p.frames()) * static_cast<double>(p.sample_period) * 1e-7;
      const std::string name = stem_of(f) + "." + o.out_ext;
      if (!o.lattice_ext.empty())
        write_file((o.out_dir.empty() || o.out_dir == "*" ? std::string(".") : o.out_dir) + "/" + stem_of(f) + "." + o.lattice_ext,
                   format_lattice(*r->lattice, {f, o.net, o.dict}, static_cast<double>(p.sample_period) * 1e-7));
      if (!o.out_mlf.empty()) {
        mlf += "\"" + (o.out_dir.empty() ? name : o.out_dir + "/" + name) + "\"\n" + labels + ".\n";
      } else {
        write_file((o.out_dir.empty() ? std::string(".") : o.out_dir) + "/" + name, labels);
      }
    });
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!o.out_mlf.empty() && batch.done() > 0) write_file(o.out_mlf, mlf);
  if (batch.done() > 0)
    cli::warn("hmmdecode", "recognised " + std::to_string(static_cast<long>(seconds)) + " s of speech at " +
                               std::to_string(static_cast<long>(seconds / std::max(elapsed, 1e-9))) + "x real time");
  return feats.size() == 1 && batch.errors() ? 1 : batch.finish();
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "Recognition (HVite): the best word sequence through a word network.\n"
      "Usage: hmmdecode -H MMF -w NET (-i MLF | -l DIR) [options] -S list DICT HMMLIST",
      "hmmdecode"};
  app.add_option("DICT", o.dict, "dictionary (HTK's)")->required()->type_name("FILE");
  app.add_option("HMMLIST", o.hmmlist, "HMM list")->required()->type_name("FILE");
  app.add_option("FEATS", o.feats, "feature files (or -S)")->type_name("FILE");
  app.add_option("-H", o.mmfs, "model file (MMF), repeatable")->required()->type_name("MMF")->allow_extra_args(false);
  app.add_option("-C", o.configs, "HTK configuration file (NATURALREADORDER, FORCECXTEXP, ALLOWXWRDEXP)")
      ->type_name("FILE")
      ->allow_extra_args(false);
  app.add_option("-S", o.script, "script file of feature files")->type_name("FILE");
  app.add_option("-w", o.net, "word network (SLF)")->type_name("NET");
  cli::add_number_run(app, "-t", o.beam, 3, "beam, and with i l: widened by i up to l when nothing reaches the end")->type_name("f [i l]");
  app.add_option("-v", o.rec.word_beam, "word-end beam (0: none)")->capture_default_str()->check(CLI::Range(0.0, 1e10));
  app.add_option("-u", o.rec.max_models, "most active models (0: no limit)")->capture_default_str()->check(CLI::Range(0, 100000000));
  app.add_option("-p", o.rec.penalty, "word insertion log penalty")->capture_default_str();
  app.add_option("-s", o.rec.lm_scale, "grammar scale")->capture_default_str();
  app.add_option("-r", o.rec.pron_scale, "pronunciation probability scale")->capture_default_str();
  app.add_option("-o", o.output,
                 "output options: N scores per frame, C times at frame centres, S no scores, T no times, W no words, M no models, X no "
                 "triphone contexts")
      ->type_name("NCSTWMX");
  app.add_option("-n", o.nbest, "N-best: i tokens per state (one per word history), and the N best sequences in the output")
      ->expected(1, 2)
      ->type_name("i [N]");
  app.add_option("-z", o.lattice_ext, "write each utterance's lattice (SLF) to the label folder with this extension (with -n)")
      ->type_name("EXT");
  app.add_flag("-f", o.rec.states, "the state alignment of each word in the output");
  app.add_flag("-m", o.rec.models, "the model alignment of each word in the output");
  app.add_option("-i", o.out_mlf, "output MLF")->type_name("MLF");
  app.add_option("-l", o.out_dir, "output label folder (in an MLF: the names' folder, '*' any)")->type_name("DIR");
  app.add_option("-y", o.out_ext, "output label extension")->capture_default_str();
  app.add_option("-j", o.threads, "threads, each recognising utterances of its own")->capture_default_str()->check(CLI::Range(1, 256));
  app.add_option("-T", o.trace, "trace: 1 = each utterance")->capture_default_str();
  app.add_flag("-A", o.echo, "echo the command line to stderr");
  return cli::run(app, argc, argv, [&] { return run(o, argc, argv); });
}
