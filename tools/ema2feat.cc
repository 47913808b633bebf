// SPDX-License-Identifier: GPL-3.0-or-later
// ema2feat — EMA tongue-sensor recordings to HTK feature files with velocity and acceleration.
//
// In:  an EMA track (EST/MOCHA .ema, XRMB .txy, Haskins .tsv/.csv, MVIEW .mat, HTK, raw float32).
// Out: per frame the six statics T1x T1y T2x T2y T3x T3y (mm, x anterior +, y up +), then
//      their deltas and delta-deltas (eq. 1-2 of the paper, or any HTS windows):
//        dx_t  = 0.5 x_{t+1} - 0.5 x_{t-1}        d2x_t = x_{t+1} - 2 x_t + x_{t-1}
//      with edge frames repeated. An HTK USER_D_A parameter file (18 floats a frame,
//      sampPeriod 50000 at 200 Hz, big-endian unless --natural), or with --raw a float32
//      stream in native order.
// Steps: pick and scale channels -> bridge short gaps -> resample to --rate -> optional
//        zero-phase low-pass -> optional normalisation -> windows.
//
// Example:
//   ema2feat --corpus mocha fsew0_001.ema fsew0_001.htk
//   ema2feat --corpus haskins --raw F01.tsv - | x2x +fa18 | head   # SPTK pipe
#include <cmath>
#include <optional>

#include "cli/cli.h"
#include "cli/file_batch.h"
#include "glossa/feat/ema_features.h"
#include "glossa/feat/normalise.h"
#include "glossa/io/raw_float.h"
#include "glossa/util/error.h"

namespace {

using namespace glossa;

struct Options {
  std::string in, out, script, format, corpus, channels, norm_out, norm_in;
  std::vector<std::string> windows;
  std::optional<double> scale;
  bool flip_x = false, flip_y = false, natural_in = false, natural = false, crc = false;
  bool raw = false, echo = false;
  int dim = 0;
  double source_rate = 0, rate = 200.0, max_gap = 0.05, lowpass = 0;
};

class Converter {
 public:
  explicit Converter(const Options& o) : o_(o), conv_(feature_options(o)) {
    if (!o.norm_in.empty()) stats_ = feat::read_stats(o.norm_in);
  }

  io::Track statics(const std::string& in) const { return conv_.statics(in); }

  void set_stats(feat::ChannelStats s) { stats_ = std::move(s); }

  void write(io::Track track, const std::string& out) const {
    if (stats_) feat::normalise(track, *stats_, o_.norm_in.empty() ? o_.norm_out : o_.norm_in);
    io::ParamFile p = conv_.features(track);
    if (o_.raw) {
      io::write_raw_floats(out, p.data);
      return;
    }
    io::write_param_file(out, p, {o_.natural ? io::native_order() : io::ByteOrder::big, o_.crc});
  }

 private:
  static feat::EmaFeatureOptions feature_options(const Options& o) {
    if (o.corpus.empty() && o.channels.empty()) throw CLI::ValidationError("--channels", "give --channels or --corpus");
    feat::EmaFeatureOptions f;
    f.format = o.format;
    f.corpus = o.corpus;
    f.channels = o.channels;
    f.scale = o.scale;
    f.flip_x = o.flip_x;
    f.flip_y = o.flip_y;
    f.read.raw_channels = o.dim;
    f.read.source_rate = o.source_rate;
    f.read.htk_order = o.natural_in ? io::native_order() : io::ByteOrder::big;
    f.rate = o.rate;
    f.max_gap = o.max_gap;
    f.lowpass = o.lowpass;
    for (const auto& w : o.windows) f.windows.push_back(io::read_window(w));
    return f;
  }

  const Options& o_;
  feat::EmaFeatures conv_;
  std::optional<feat::ChannelStats> stats_;
};

int convert(const Options& o, int argc, char** argv) {
  if (o.echo) cli::echo_command_line(argc, argv);
  if (!o.norm_in.empty() && !o.norm_out.empty())
    throw CLI::ValidationError("--norm-in", "use --norm-out on training data or --norm-in, not both");
  std::vector<std::string> args;
  for (const std::string& a : {o.in, o.out})
    if (!a.empty()) args.push_back(a);
  const io::FileBatch files(args, o.script);
  Converter conv(o);
  if (o.norm_out.empty()) return files.run("ema2feat", [&](const io::FilePair& f) { conv.write(conv.statics(f.in), f.out); });
  // Normalising from these files: statistics need every file before any is written.
  const std::vector<io::FilePair>& jobs = files.pairs();
  cli::Batch batch("ema2feat");
  std::vector<std::pair<const io::FilePair*, io::Track>> done;
  feat::StatsAccumulator acc;
  for (const io::FilePair& j : jobs)
    batch.item([&] {
      io::Track t = conv.statics(j.in);
      acc.add(t);
      done.emplace_back(&j, std::move(t));
    });
  if (done.empty()) return batch.finish();
  feat::ChannelStats stats = acc.finish();
  feat::write_stats(o.norm_out, stats);
  conv.set_stats(stats);
  cli::Batch writes("ema2feat");
  for (auto& [job, track] : done) writes.item([&] { conv.write(std::move(track), job->out); });
  std::cerr << "ema2feat: Done " << writes.done() << " files, " << batch.errors() + writes.errors() << " with errors\n";
  return writes.done() == 0 ? 1 : (jobs.size() == 1 && writes.errors() ? 1 : 0);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "EMA tongue-sensor tracks to HTK features: T1x T1y T2x T2y T3x T3y, deltas, "
      "delta-deltas (eq. 1-3).\nUsage: ema2feat [options] IN OUT | ema2feat [options] -S list",
      "ema2feat"};
  app.add_option("IN", o.in, "input EMA track")->type_name("FILE");
  app.add_option("OUT", o.out, "output feature file ('-' = stdout)")->type_name("FILE");
  app.add_option("-S,--script", o.script, "script file of 'IN OUT' pairs")->type_name("FILE");
  app.add_flag("-A", o.echo, "echo the command line to stderr");
  app.add_option("-f,--format", o.format, "input format: est txy csv tsv mat htk raw [from extension]")->type_name("FMT");
  app.add_option("--corpus", o.corpus, "known corpus settings: mocha xrmb haskins glossa")->type_name("NAME");
  app.add_option("-c,--channels", o.channels, "six source channels for T1x,T1y,T2x,T2y,T3x,T3y (names or 0-based indices; a|b = a, else b)")
      ->type_name("LIST");
  app.add_option("--scale", o.scale, "multiply input values by this to get mm [1, or the corpus']")->type_name("S");
  app.add_flag("--flip-x", o.flip_x, "negate x (when the source's x grows towards the back)");
  app.add_flag("--flip-y", o.flip_y, "negate y (when the source's y grows downwards)");
  app.add_option("--dim", o.dim, "raw input: values per frame")->check(CLI::Range(1, 100000));
  app.add_option("--source-rate", o.source_rate, "input frame rate in Hz (raw input, or to override the file)")
      ->check(CLI::Range(0.001, 1e6));
  app.add_flag("--natural-in", o.natural_in, "HTK input is in natural byte order");
  app.add_option("--max-gap", o.max_gap, "longest run of missing samples to interpolate, seconds")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 3600.0));
  app.add_option("-r,--rate", o.rate, "output frame rate in Hz")->capture_default_str()->check(CLI::Range(1.0, 100000.0));
  app.add_option("--lowpass", o.lowpass, "zero-phase low-pass cut-off in Hz (0 = none)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 50000.0));
  app.add_option("--norm-out", o.norm_out, "compute per-channel mean/stddev over all inputs, write them here, normalise")
      ->type_name("FILE");
  app.add_option("--norm-in", o.norm_in, "normalise with statistics from --norm-out")->type_name("FILE");
  app.add_option("-w,--window", o.windows, "HTS window file, repeatable, static window first [eq. 1-2]")
      ->allow_extra_args(false)
      ->type_name("FILE");
  app.add_flag("--natural", o.natural, "write the HTK file in natural (native) byte order");
  app.add_flag("--crc", o.crc, "append HTK's _K checksum");
  app.add_flag("--raw", o.raw, "write a float32 stream (native order, no header) instead of HTK");
  return cli::run(app, argc, argv, [&] { return convert(o, argc, argv); });
}
