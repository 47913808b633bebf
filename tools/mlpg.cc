// SPDX-License-Identifier: GPL-3.0-or-later
// mlpg — maximum-likelihood trajectory generation (eq. 4 of the paper), from models and a
// label, or as a drop-in for SPTK 3.9's mlpg on a pdf stream.
//
// Model mode (-H given):
//   mlpg -H MMF [--tree TREES | --list TIEDLIST] [-w WIN]... LABEL > trajectory
//   The label's models (directly, through the tied list, or through the trees) are joined;
//   state durations come from a state-level label; else, with state-duration models
//   (--dur-mmf, found like the models through --dur-list or --dur-tree), a timed phone's
//   frames are shared as HTS shares them (d = mu + rho sigma^2) and an untimed one takes the
//   means; else (or --split proportional) by expected duration 1/(1 - a_ii). Then the static
//   trajectory that maximises the likelihood of [c, dc, d2c] is solved exactly. With --joint
//   (hmmjoint) and --acoustic, each frame's Gaussian is first conditioned on that frame of the
//   utterance's speech features.
// Pdf mode (SPTK's interface):
//   mlpg [-m M | -l L] [-d COEF... | -d FILE]... [-r N T1 [T2]] [-i 0|1|2] [-s S] [PDFS] > params
//   Each input frame: L*W means then L*W variances (-i 0), inverse variances (-i 1), or
//   mean/variance and inverse variances (-i 2), float32 native order. -s is accepted and
//   ignored: the solution here is exact, not SPTK's recursive approximation. With
//   --lookahead N, frames are written as the stream comes: frame t once frame t+N is in,
//   from the equations complete by then (at the end, the rest exactly).
//
// Out: float32, frames x static dimension, native order (SPTK's layout); --htk an HTK USER
//      parameter file; --text one frame per line. SIGPIPE (mlpg ... | head) ends it quietly.
//
// Solution: per dimension, the banded normal equations W'U^-1W c = W'U^-1 mu by L D L',
// O(T w^2), with HTS's edge rule (a dynamic row whose window reaches past an end is dropped).
//
// Examples:
//   mlpg -H tied/hmmdefs --tree tied/trees --triphones utt.lab > utt.f32
//   nrand -l 1200 | ... | mlpg -l 6 -d -0.5 0 0.5 -d 1 -2 1 > params.f32
#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>

#include "cli/cli.h"
#include "glossa/gen/mlpg.h"
#include "glossa/gen/model_system.h"
#include "glossa/gen/text_labels.h"
#include "glossa/io/htk_param.h"
#include "glossa/io/raw_float.h"
#include "glossa/tree/context.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"
#include "glossa/util/zeroed_buffer.h"

namespace {

using namespace glossa;

struct Options {
  // model mode
  std::vector<std::string> mmfs, window_files;
  std::string tree_file, list_file, label, state_labels, gv_file, joint_file, acoustic_file, ci = "sil,sp", skip = "sp";
  std::string pinyin, lexicon;
  double rate = 1.0;
  std::string dur_mmf, dur_tree, dur_list, split = "durations";
  long long period = 50000;
  bool triphones = false;
  int gv_iterations = 20;
  // pdf mode
  int order = 25, length = 0, input_type = 0, sptk_range = 30, lookahead = -1;
  std::string pdf_file;
  std::vector<io::Window> sptk_windows;  // from -d / -r
  // output
  std::string out = "-";
  bool htk = false, text = false;
};

void write_output(const Options& o, const std::vector<double>& c, int dim,
                  io::ParamKind kind = io::ParamKind{static_cast<std::uint16_t>(io::BaseKind::user)}) {
  if (o.htk) {
    io::ParamFile p;
    p.sample_period = static_cast<std::int32_t>(o.period);
    p.kind = kind;
    p.dim = dim;
    p.data.assign(c.begin(), c.end());
    io::write_param_file(o.out, p);
    return;
  }
  AtomicFile f(o.out, !o.text);
  if (o.text) {
    char buf[40];
    for (std::size_t i = 0; i < c.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%.7g%c", c[i], (i + 1) % static_cast<std::size_t>(dim) ? ' ' : '\n');
      f.write(buf);
    }
  } else {
    std::vector<float> v(c.begin(), c.end());
    f.write(v.data(), v.size() * sizeof(float));
  }
  f.commit();
}

int model_mode(const Options& o) {
  if (o.pinyin.empty() == o.label.empty()) throw CLI::ValidationError("LABEL", "model mode needs a label file or --pinyin, not both");
  if (o.pinyin.empty() != o.lexicon.empty()) throw CLI::ValidationError("--pinyin/--lexicon", "go together");
  if ((!o.dur_tree.empty() || !o.dur_list.empty()) && o.dur_mmf.empty())
    throw CLI::ValidationError("--dur-tree/--dur-list", "go with --dur-mmf");
  if (o.joint_file.empty() != o.acoustic_file.empty()) throw CLI::ValidationError("--joint/--acoustic", "go together");
  gen::SystemFiles files{o.mmfs, o.list_file, o.tree_file, o.window_files, "", "", "", o.gv_file, o.joint_file};
  if (o.split == "durations") {
    files.dur_mmf = o.dur_mmf;
    files.dur_list = o.dur_list;
    files.dur_tree = o.dur_tree;
  }
  const gen::ModelSystem system(files);
  const std::string source = o.pinyin.empty() ? o.label : "--pinyin";
  io::Labels labels = o.pinyin.empty() ? io::read_htk_labels(o.label) : gen::pinyin_labels(o.pinyin, io::read_lexicon(o.lexicon), source);
  if (o.triphones) {
    tree::ContextOptions co;
    co.independent.clear();
    co.skip.clear();
    for (auto f : split_on(o.ci, ','))
      if (!f.empty()) co.independent.emplace(f);
    for (auto f : split_on(o.skip, ','))
      if (!f.empty()) co.skip.emplace(f);
    labels = tree::expand_triphones(labels, co);
  }
  gen::GenerateOptions go;
  go.period = o.period;
  go.gv_iterations = o.gv_iterations;
  go.rate = o.rate;
  io::ParamFile acoustic;
  if (!o.acoustic_file.empty()) {
    acoustic = io::read_param_file(o.acoustic_file);
    go.acoustic = &acoustic;
  }
  const gen::Trajectory tr = system.generate(labels, source, go);
  if (!o.state_labels.empty()) io::write_htk_labels(o.state_labels, gen::state_labels(labels, tr.spans, o.period));
  write_output(o, tr.values, tr.static_dim, tr.kind);
  return 0;
}

// --lookahead: each frame written as soon as the look-ahead after it has come, and flushed at
// once when the input is a pipe (a live stream), so the output follows the input
int lookahead_mode(const Options& o, const std::vector<io::Window>& windows, int L, int W, const std::string& in) {
  if (o.htk || o.text) throw CLI::ValidationError("--lookahead", "writes the float32 stream, not --htk or --text");
  io::RawFrameReader reader(in, 2 * L * W);
  struct stat st {};
  const bool live = in == "-" ? (fstat(0, &st) != 0 || !S_ISREG(st.st_mode)) : false;
  std::FILE* out = o.out == "-" ? stdout : std::fopen(o.out.c_str(), "wb");
  if (!out) throw Error(o.out, "", std::string("cannot write: ") + std::strerror(errno));
  auto put = [&](const float* c) {
    if (std::fwrite(c, sizeof(float), static_cast<std::size_t>(L), out) != static_cast<std::size_t>(L) || (live && std::fflush(out) != 0))
      throw Error(o.out, "", std::string("cannot write: ") + std::strerror(errno));
  };
  gen::mlpg_lookahead(
      L, W, o.input_type, windows, o.lookahead, [&](float* f) { return reader.next(f); }, put, in);
  if (std::fflush(out) != 0 || (out != stdout && std::fclose(out) != 0))
    throw Error(o.out, "", std::string("cannot write: ") + std::strerror(errno));
  return 0;
}

int pdf_mode(const Options& o) {
  const int L = o.length > 0 ? o.length : o.order + 1;
  std::vector<io::Window> windows = o.sptk_windows;
  windows.insert(windows.begin(), io::Window{{1.0}});
  const int W = static_cast<int>(windows.size());
  const std::string in = o.pdf_file.empty() ? "-" : o.pdf_file;
  if (o.lookahead >= 0) return lookahead_mode(o, windows, L, W, in);
  if (o.htk || o.text) {
    const std::vector<float> raw = io::read_raw_floats(in, 2 * L * W);
    write_output(o, gen::mlpg(gen::pdfs_from_stream(raw, L, W, o.input_type, in), windows), L);
    return 0;
  }
  // the float32 pipe: from the stream's floats (a file mapped, not copied) straight to the output's
  const io::MappedRawFloats raw(in, 2 * L * W);
  const std::size_t frames = raw.size() / (2 * static_cast<std::size_t>(L * W));
  const ZeroedBuffer c(frames * static_cast<std::size_t>(L) * sizeof(float));
  gen::mlpg_stream(raw.data(), raw.size(), L, W, o.input_type, windows, c.as<float>(), in);
  AtomicFile f(o.out, true);
  f.write(c.data(), frames * static_cast<std::size_t>(L) * sizeof(float));
  f.commit();
  return 0;
}

// SPTK's -d takes a run of numbers (negative ones too) or a file of float32 coefficients, and
// -r takes 2 or 3 numbers: both are taken out of argv before CLI11 sees it.
std::vector<char*> take_sptk_windows(int argc, char** argv, Options& o) {
  std::vector<char*> rest{argv[0]};
  bool have_r = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-d") {
      io::Window w;
      if (i + 1 < argc && !parse_double(argv[i + 1])) {
        const std::string bytes = read_file(argv[++i]);
        if (bytes.empty() || bytes.size() % 4) throw Error(argv[i], "", "a coefficient file holds float32 values");
        std::vector<float> f(bytes.size() / 4);
        std::memcpy(f.data(), bytes.data(), bytes.size());
        w.coef.assign(f.begin(), f.end());
      } else {
        while (i + 1 < argc && parse_double(argv[i + 1])) w.coef.push_back(*parse_double(argv[++i]));
      }
      if (w.coef.empty() || w.coef.size() % 2 == 0)
        throw CLI::ValidationError("-d", "a window needs an odd number of coefficients, got " + std::to_string(w.coef.size()));
      o.sptk_windows.push_back(std::move(w));
    } else if (a == "-r") {
      std::vector<long long> v;
      while (i + 1 < argc && v.size() < 3 && parse_int(argv[i + 1])) v.push_back(*parse_int(argv[++i]));
      if (v.size() < 2 || v[0] < 1 || v[0] > 2 || (v[0] == 2 && v.size() < 3) || v[1] < 1 || (v.size() == 3 && v[2] < 1))
        throw CLI::ValidationError("-r", "expected -r 1 T1 or -r 2 T1 T2 (positive widths)");
      auto r = gen::regression_windows(static_cast<int>(v[0]), static_cast<int>(v[1]), v.size() == 3 ? static_cast<int>(v[2]) : 1);
      o.sptk_windows.insert(o.sptk_windows.end(), r.begin() + 1, r.end());
      have_r = true;
    } else {
      rest.push_back(argv[i]);
    }
  }
  if (have_r && o.sptk_windows.size() > 2) throw CLI::ValidationError("-d/-r", "-d and -r cannot be used together");
  return rest;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "Maximum-likelihood parameter generation: from models and a label (-H), or from a pdf stream "
      "(SPTK mlpg's interface; -d and -r as in SPTK).\n"
      "Usage: mlpg -H MMF [--tree TREES | --list TIEDLIST] [--dur-mmf DUR] [-w WIN]... LABEL\n"
      "       mlpg [-m M | -l L] [-d COEF... | -d FILE]... [-r N T1 [T2]] [-i 0|1|2] [PDFS]",
      "mlpg"};
  app.add_option("-H", o.mmfs, "model file (MMF), repeatable: model mode")->type_name("MMF")->allow_extra_args(false);
  app.add_option("--tree", o.tree_file, "decision trees (HHEd ST format) for models the MMF lacks")->type_name("FILE");
  app.add_option("--list", o.list_file, "tied HMM list (logical physical)")->type_name("FILE");
  app.add_option("--dur-mmf", o.dur_mmf, "state-duration models (hmmdur): they share each timed phone among its states")->type_name("MMF");
  app.add_option("--dur-tree", o.dur_tree, "decision trees of the duration models (for contexts they lack)")->type_name("FILE");
  app.add_option("--dur-list", o.dur_list, "tied list of the duration models")->type_name("FILE");
  app.add_option("--split", o.split, "how a timed phone's frames go to its states: durations (with --dur-mmf) or proportional")
      ->capture_default_str()
      ->check(CLI::IsMember({"durations", "proportional"}));
  app.add_option("-w,--window", o.window_files, "HTS window file, repeatable [eq. 1-2]")->type_name("FILE")->allow_extra_args(false);
  app.add_option("--pinyin", o.pinyin, "a sentence in tone-numbered pinyin instead of LABEL (untimed, through --lexicon)")
      ->type_name("TEXT");
  app.add_option("--lexicon", o.lexicon, "with --pinyin: syllable -> phones (HTK dictionary)")->type_name("FILE");
  app.add_option("--rate", o.rate, "speaking rate of untimed phones with --dur-mmf (hts_engine's -r: 2 = twice as fast)")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 10.0));
  app.add_flag("--triphones", o.triphones, "expand monophone labels to triphones first (mono2tri's convention)");
  app.add_option("--ci", o.ci, "with --triphones: context-independent phones")->capture_default_str();
  app.add_option("--skip", o.skip, "with --triphones: phones context looks through")->capture_default_str();
  app.add_option("--period", o.period, "frame period in 100 ns (label times to frames; HTK output)")
      ->capture_default_str()
      ->check(CLI::Range(1LL, 100000000LL));
  app.add_option("--state-labels", o.state_labels, "write the state durations used, as HSMMAlign labels")->type_name("FILE");
  app.add_option("--gv", o.gv_file, "global variance pdf (one-state MMF or 'mean variance' lines): off unless given")->type_name("FILE");
  app.add_option("--joint", o.joint_file, "joint acoustic-articulatory states (hmmjoint): condition on --acoustic")->type_name("FILE");
  app.add_option("--acoustic", o.acoustic_file, "with --joint: the utterance's acoustic features (HTK, frame-synchronous)")
      ->type_name("FILE");
  app.add_option("--gv-iterations", o.gv_iterations, "global variance iterations")->capture_default_str()->check(CLI::Range(1, 1000));
  app.add_option("-m", o.order, "pdf mode: order of vector")->capture_default_str()->check(CLI::Range(0, 100000));
  app.add_option("-l", o.length, "pdf mode: length of vector [m+1]")->check(CLI::Range(1, 100000));
  app.add_option("-i", o.input_type, "pdf mode: input (0: mean, var; 1: mean, 1/var; 2: mean/var, 1/var)")
      ->capture_default_str()
      ->check(CLI::Range(0, 2));
  app.add_option("-s", o.sptk_range, "pdf mode: SPTK's recursion range, accepted and ignored (exact solution)")->capture_default_str();
  app.add_option("--lookahead", o.lookahead,
                 "pdf mode: write each frame once N frames after it are in (a stream, bounded memory), not at the end")
      ->type_name("N")
      ->check(CLI::Range(0, 1000000));
  app.add_option("INPUT", o.label, "model mode: label file; pdf mode: pdf stream [stdin]")->type_name("FILE");
  app.add_option("-o", o.out, "output file")->capture_default_str();
  app.add_flag("--htk", o.htk, "write an HTK USER parameter file");
  app.add_flag("--text", o.text, "write text, one frame per line");
  std::vector<char*> args;
  try {
    args = take_sptk_windows(argc, argv, o);
  } catch (const CLI::ValidationError& e) {
    std::fprintf(stderr, "mlpg: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mlpg: %s\n", e.what());
    return 1;
  }
  return cli::run(app, static_cast<int>(args.size()), args.data(), [&] {
    if (o.htk && o.text) throw CLI::ValidationError("--htk/--text", "choose one output form");
    if (o.mmfs.empty()) {
      o.pdf_file = o.label;
      if (o.sptk_windows.empty() && !o.window_files.empty())
        for (std::size_t k = 1; k < o.window_files.size(); ++k) o.sptk_windows.push_back(io::read_window(o.window_files[k]));
      return pdf_mode(o);
    }
    if (!o.sptk_windows.empty()) throw CLI::ValidationError("-d/-r", "model mode takes windows with -w");
    return model_mode(o);
  });
}
