// SPDX-License-Identifier: GPL-3.0-or-later
// emasynth — the virtual speaker's tongue: timed phone labels to T1/T2/T3 sensor tracks.
//
// In:  HTK label files (100 ns units) and an articulation configuration
//      (docs/formats/articulation.md; recipes/mandarin/conf/articulation.conf for Mandarin).
// Out: one track per utterance at the configuration's rate (200 Hz for Mandarin): a TSV
//      with a time column and <sensor>x/<sensor>y columns in mm (what ema2feat reads), headed
//      by a comment that marks it synthetic; or a float32 stream (--raw).
//
// Example:
//   emasynth -C recipes/mandarin/conf/articulation.conf cmn_0001.lab cmn_0001.tsv
//   emasynth -C articulation.conf --seed 7 -S lab2ema.scp
#include <cmath>
#include <cstdio>

#include "cli/cli.h"
#include "cli/file_batch.h"
#include "glossa/io/label.h"
#include "glossa/synth/articulation.h"
#include "glossa/synth/sensor_synthesis.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace {

using namespace glossa;

struct Options {
  std::vector<std::string> args;
  std::string config, script;
  std::uint64_t seed = 1;
  double variation_scale = 1;
  bool raw = false, echo = false;
};

void write_tsv(const std::string& path, const synth::SensorTracks& t, const std::string& utt, const Options& o) {
  std::string s;
  s += "# SYNTHETIC tongue-sensor tracks of the glossa virtual speaker (emasynth); not a recording\n";
  s += "# utterance " + utt + ", seed " + std::to_string(o.seed) + ", configuration " + o.config + ", mm\n";
  s += "time";
  for (const auto& c : t.channels) s += "\t" + c;
  s += "\n";
  char buf[64];
  const std::size_t nch = t.channels.size();
  for (std::size_t i = 0; i < t.frames(); ++i) {
    std::snprintf(buf, sizeof buf, "%.6f", static_cast<double>(i) / t.rate);
    s += buf;
    for (std::size_t c = 0; c < nch; ++c) {
      std::snprintf(buf, sizeof buf, "\t%.4f", static_cast<double>(t.values[i * nch + c]));
      s += buf;
    }
    s += "\n";
  }
  write_file(path, s);
}

void synthesise(const synth::Articulation& a, const std::string& in, const std::string& out, const Options& o) {
  io::Labels labels = io::read_htk_labels(in);
  const std::string utt = stem_of(in);
  synth::SensorTracks t = synth::synthesise_sensors(a, labels, utt, o.seed, in);
  for (float v : t.values)
    if (!std::isfinite(v)) throw Error(in, "", "synthesis gave a non-finite value (check the configuration)");
  if (o.raw)
    write_file(out, std::string_view(reinterpret_cast<const char*>(t.values.data()), t.values.size() * sizeof(float)));
  else
    write_tsv(out, t, utt, o);
}

int run(const Options& o, int argc, char** argv) {
  if (o.echo) cli::echo_command_line(argc, argv);
  synth::Articulation a = synth::read_articulation(o.config);
  a.variation.target *= o.variation_scale;
  a.variation.timing *= o.variation_scale;
  a.variation.drift *= o.variation_scale;
  a.variation.noise *= o.variation_scale;
  return io::FileBatch(o.args, o.script, "LAB OUT").run("emasynth", [&](const io::FilePair& f) { synthesise(a, f.in, f.out, o); });
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "Timed phone labels to synthetic tongue-sensor tracks (the virtual speaker).\n"
      "Usage: emasynth -C CONFIG [options] LAB OUT | emasynth -C CONFIG [options] -S list",
      "emasynth"};
  app.add_option("FILES", o.args, "LAB OUT (OUT '-' = stdout)")->type_name("FILE");
  app.add_option("-C,--config", o.config, "articulation configuration")->required()->type_name("FILE");
  app.add_option("-S,--script", o.script, "script file of 'LAB OUT' pairs")->type_name("FILE");
  app.add_option("--seed", o.seed, "seed of the token-to-token variation")->capture_default_str();
  app.add_option("--variation-scale", o.variation_scale, "multiply every variation size (0 = none)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));
  app.add_flag("--raw", o.raw, "write float32 frames (native order) instead of TSV");
  app.add_flag("-A", o.echo, "echo the command line to stderr");
  return cli::run(app, argc, argv, [&] { return run(o, argc, argv); });
}
