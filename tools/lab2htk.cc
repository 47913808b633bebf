// SPDX-License-Identifier: GPL-3.0-or-later
// lab2htk — corpus label files to HTK label files or an MLF.
//
// In:  "start end phone" in seconds (MOCHA-TIMIT, XRMB), Praat TextGrids (one tier, by name),
//      or HTK label files (100 ns units). The format comes from the extension (.TextGrid) or
//      the content (times with a decimal point are seconds), or --format.
// Out: HTK label files "start end name" in 100 ns units, or one MLF (-i) with "*/utt.lab"
//      patterns. Optionally phones are renamed or deleted by a table (--map), repeated
//      neighbours merged, and the labels checked against a feature file's length: a label
//      past the end is an error unless --clip cuts it.
//
// Example:
//   lab2htk --features fsew0_001.htk --clip fsew0_001.lab fsew0_001.htk.lab
//   lab2htk -i train.mlf --tier phones data/*.TextGrid
#include <cmath>
#include <filesystem>

#include "cli/cli.h"
#include "cli/file_batch.h"
#include "glossa/io/htk_param.h"
#include "glossa/io/label_bounds.h"
#include "glossa/io/mlf.h"
#include "glossa/io/phone_map.h"
#include "glossa/io/script.h"
#include "glossa/io/seconds_labels.h"
#include "glossa/io/textgrid.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace {

using namespace glossa;

struct Options {
  std::vector<std::string> args;
  std::string script, mlf, format, tier = "phones", map, features, feature_dir, feature_ext = "htk";
  std::string empty_name = "sil";
  bool strict_map = false, merge = false, clip = false, natural = false, echo = false;
  double tolerance = -1;  // seconds; < 0 = one frame
};

io::Labels from_textgrid(const std::string& path, const Options& o) {
  io::TextGrid g = io::read_textgrid(path);
  const io::TextGridTier* tier = g.tier(o.tier);
  if (!tier) {
    std::string names;
    for (const auto& t : g.tiers) names += (names.empty() ? "" : ", ") + t.name;
    throw Error(path, "", "no tier named '" + o.tier + "' (tiers: " + names + "); use --tier");
  }
  if (tier->tier_class != "IntervalTier") throw Error(path, "tier " + o.tier, "is a point tier, not an interval tier");
  io::Labels out;
  for (const auto& it : tier->items) {
    io::Label lab;
    lab.start = io::seconds_to_htk(it.xmin);
    lab.end = io::seconds_to_htk(it.xmax);
    std::string_view text = trim(it.text);
    lab.name = text.empty() ? o.empty_name : std::string(text);
    if (lab.name.find_first_of(" \t") != std::string::npos)
      throw Error(path, "tier " + o.tier, "label '" + lab.name + "' contains blanks, which HTK labels cannot hold");
    out.push_back(std::move(lab));
  }
  return out;
}

io::Labels read_any(const std::string& path, const Options& o) {
  std::string fmt = lower(o.format);
  if (fmt.empty()) {
    if (extension_of(path) == "textgrid")
      fmt = "textgrid";
    else
      fmt = io::looks_like_seconds(read_file(path)) ? "sec" : "htk";
  }
  if (fmt == "textgrid") return from_textgrid(path, o);
  if (fmt == "sec") return io::read_seconds_labels(path);
  return io::read_htk_labels(path);
}

class Converter {
 public:
  explicit Converter(const Options& o) : o_(o) {
    if (!o.map.empty()) {
      map_ = io::read_phone_map(o.map);
      map_->strict = o.strict_map;
    }
  }

  io::Labels convert(const std::string& in) const {
    io::Labels labels = read_any(in, o_);
    if (map_) labels = io::apply_phone_map(labels, *map_, in);
    if (o_.merge) labels = io::merge_repeats(labels);
    const std::string feats = features_for(in);
    if (!feats.empty()) {
      io::ParamFile p = io::read_param_file(feats, {o_.natural ? io::native_order() : io::ByteOrder::big});
      io::LabelBounds b;
      b.end = static_cast<long long>(p.frames()) * p.sample_period;
      b.tolerance = o_.tolerance < 0 ? p.sample_period : io::seconds_to_htk(o_.tolerance);
      b.clip = o_.clip;
      labels = io::fit_labels(labels, b, in, feats);
    }
    if (labels.empty()) throw Error(in, "", "no labels");
    return labels;
  }

 private:
  std::string features_for(const std::string& in) const {
    if (!o_.features.empty()) return o_.features;
    if (o_.feature_dir.empty()) return "";
    return (std::filesystem::path(o_.feature_dir) / (stem_of(in) + "." + o_.feature_ext)).string();
  }
  const Options& o_;
  std::optional<io::PhoneMap> map_;
};

int run(const Options& o, int argc, char** argv) {
  if (o.echo) cli::echo_command_line(argc, argv);
  if (o.mlf.empty()) {
    const io::FileBatch files(o.args, o.script);
    if (!o.features.empty() && files.pairs().size() > 1)
      throw CLI::ValidationError("--features", "one feature file for many label files; use --feature-dir");
    Converter conv(o);
    return files.run("lab2htk", [&](const io::FilePair& f) { io::write_htk_labels(f.out, conv.convert(f.in)); });
  }
  // Gathering into one MLF: the label files from the command line, or one a line of the script.
  std::vector<std::string> ins = o.args;
  if (!o.script.empty()) {
    if (!o.args.empty()) throw CLI::ValidationError("FILES", "give files or -S list, not both");
    for (const auto& e : io::read_script(o.script, io::ScriptColumns::one)) ins.push_back(e.in);
  }
  if (ins.empty()) throw CLI::ValidationError("FILES", "expected label files to gather into the MLF");
  if (!o.features.empty() && ins.size() > 1)
    throw CLI::ValidationError("--features", "one feature file for many label files; use --feature-dir");
  Converter conv(o);
  cli::Batch batch("lab2htk");
  io::Mlf mlf;
  for (const std::string& in : ins) batch.item([&] { mlf.entries.push_back({"*/" + stem_of(in) + ".lab", conv.convert(in), {}}); });
  if (batch.done() > 0) io::write_mlf(o.mlf, mlf);
  return ins.size() == 1 && batch.errors() ? 1 : batch.finish();
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "Corpus labels (seconds, TextGrid, HTK) to HTK label files or an MLF.\n"
      "Usage: lab2htk [options] IN OUT | lab2htk [options] -i MLF FILE... | lab2htk [options] -S list",
      "lab2htk"};
  app.add_option("FILES", o.args, "IN OUT, or with -i the label files")->type_name("FILE");
  app.add_option("-S,--script", o.script, "script file: 'IN OUT' pairs, or one IN per line with -i")->type_name("FILE");
  app.add_option("-i,--mlf", o.mlf, "write one MLF with \"*/utt.lab\" patterns instead of label files")->type_name("MLF");
  app.add_flag("-A", o.echo, "echo the command line to stderr");
  app.add_option("-f,--format", o.format, "input format [from extension / content]")
      ->check(CLI::IsMember({"sec", "textgrid", "htk"}, CLI::ignore_case));
  app.add_option("--tier", o.tier, "TextGrid tier to convert")->capture_default_str();
  app.add_option("--empty", o.empty_name, "name for empty TextGrid intervals")->capture_default_str();
  app.add_option("-m,--map", o.map, "phone mapping table: 'from to' per line, to '-' deletes")->type_name("FILE");
  app.add_flag("--strict-map", o.strict_map, "a phone missing from --map is an error");
  app.add_flag("--merge", o.merge, "merge touching neighbours with the same name (after --map)");
  app.add_option("--features", o.features, "check the labels against this HTK feature file's length")->type_name("FILE");
  app.add_option("--feature-dir", o.feature_dir, "check each IN against DIR/<stem>.<ext>")->type_name("DIR");
  app.add_option("--feature-ext", o.feature_ext, "extension of feature files in --feature-dir")->capture_default_str();
  app.add_flag("--natural", o.natural, "feature files are in natural byte order");
  app.add_option("--tolerance", o.tolerance, "seconds a label may run past the features [one frame]")->check(CLI::Range(0.0, 3600.0));
  app.add_flag("--clip", o.clip, "cut labels that run past the end of the features");
  return cli::run(app, argc, argv, [&] { return run(o, argc, argv); });
}
