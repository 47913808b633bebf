// SPDX-License-Identifier: GPL-3.0-or-later
// hmminit — initial HMMs from data: HInit's segmental k-means, or HCompV's flat start.
//
// In:  HTK feature files (-S), their labels (-I MLF or -L folder), a prototype (an HTK
//      definition file, whose kind the data must have: HInit's last argument with -l, or -H)
//      or prototype options (--states; the kind and vector size come from the data; --kind
//      writes another), macro files (-H, e.g. HCompV's vFloors after the ~o line, as HInit
//      takes them), and the phones to initialise: -l PHONE, or an HMM list.
// Out: in -M DIR an HTK text MMF: DIR/PHONE (with -l; -o renames the model; the model alone,
//      as HInit writes it) or DIR/hmmdefs (every phone of the list), and with a variance
//      floor macro DIR/vFloors (hmmdefs carries the same macro).
//
// The variance floor: the ~v "varFloor1" of a -H file, else with -f (or --flat) one at -f
// times the global variance (HCompV's), else -v (HInit's 0.01).
//
//   default  HInit: each phone's labelled segments (HTK's frames: floor(start/period) to
//            floor(end/period), inclusive) are cut uniformly among its emitting states, then
//            re-aligned by Viterbi and re-estimated until the average log likelihood per
//            segment changes by less than -e (summed in float, as HInit decides) or -i
//            iterations pass (HInit's rules; --exact-convergence, --rel-e and
//            --rounded-segments are glossa's alternatives). A phone with fewer than -m
//            usable examples keeps the flat start, with a warning.
//   --flat   HCompV: the global mean and variance in every state of every model.
//
// Example (the paper's 5-state models on 18-dimensional articulatory features):
//   hmminit --states 5 -S train.scp -I train.mlf -M hmm0 monophones
#include <chrono>
#include <filesystem>
#include <iostream>

#include "cli/cli.h"
#include "cli/train_options.h"
#include "glossa/hmm/initialise.h"
#include "glossa/hmm/mmf.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"

namespace {

using namespace glossa;
using namespace glossa::hmm;

struct Options {
  DataOptions data;
  std::vector<std::string> mmfs;  // -H: a prototype and macro files
  std::string out_dir, label, out_name, list, mmf_name = "hmmdefs", kind;
  int states = 5, max_iterations = 20, min_examples = 3, trace = 0;
  double min_variance = 0.01, mix_floor = 0, floor_fraction = 0.01, self_loop = 0.6;
  Convergence convergence;
  bool rounded_segments = false, floor_given = false;
  bool flat = false, echo = false;
};

// A copy of the prototype's one model under a new name, with its own states and transitions.
void add_model(ModelSet& set, const ModelSet& proto, const std::string& name) {
  const Model& p = proto.models.front();
  Model m;
  m.name = name;
  for (int s : p.states) {
    State st = proto.states[s];
    st.macro.clear();
    set.states.push_back(std::move(st));
    m.states.push_back(static_cast<int>(set.states.size() - 1));
  }
  Transitions t = proto.transitions[p.trans];
  t.macro.clear();
  set.transitions.push_back(std::move(t));
  m.trans = static_cast<int>(set.transitions.size() - 1);
  set.models.push_back(std::move(m));
}

int run(Options& o, int argc, char** argv) {
  if (o.echo) cli::echo_command_line(argc, argv);
  const auto started = std::chrono::steady_clock::now();
  if (o.label.empty() && o.list.empty()) throw CLI::ValidationError("-l/HMMLIST", "give -l PHONE or an HMM list");
  if (!o.out_name.empty() && o.label.empty()) throw CLI::ValidationError("-o", "-o names the model of -l");

  // The -H files (and, with -l, the last argument: HInit's prototype): one model, the
  // prototype, and macros.
  std::vector<std::string> definitions = o.mmfs;
  if (!o.label.empty() && !o.list.empty()) definitions.push_back(o.list);
  ModelSet proto, macros;
  std::string proto_path;
  for (const auto& path : definitions) {
    ModelSet s;
    load_mmf(path, s);
    for (const auto& [name, v] : s.variance_floors) macros.variance_floors[name] = v;
    if (s.models.empty()) continue;
    if (!proto_path.empty() || s.models.size() != 1)
      throw Error(
          path, "",
          s.models.size() != 1 ? "a prototype file must define exactly one model" : "a second prototype (the first is " + proto_path + ")");
    s.require_single_gaussian("initialisation");
    proto = std::move(s);
    proto.variance_floors.clear();
    proto_path = path;
  }
  if (!o.label.empty() && !o.list.empty() && proto_path != o.list)
    throw Error(o.list, "", "with -l, the last argument is the prototype (HInit's): it defines no model");

  // The phones, and a prototype whose vector size the data decide if no file gives it.
  std::vector<std::string> phones;
  if (!o.label.empty())
    phones.push_back(o.label);
  else
    for (const auto& e : read_hmm_list(o.list)) phones.push_back(e.physical);
  std::sort(phones.begin(), phones.end());
  phones.erase(std::unique(phones.begin(), phones.end()), phones.end());

  const io::ByteOrder order = o.data.byte_order();
  const std::vector<std::string> files = o.data.feature_files();
  std::string declared;  // --kind: the kind written, whatever the data say
  if (!o.kind.empty()) {
    try {
      declared = io::ParamKind::parse(o.kind).to_string();
    } catch (const Error& e) {
      throw CLI::ValidationError("--kind", e.what());
    }
  }
  if (proto_path.empty()) {
    // As HInit's prototype would have to: the kind and vector size of the data.
    const io::ParamFile first = io::read_param_file(files.front(), {order});
    const std::string kind = first.kind.without(io::qual::C).without(io::qual::K).to_string();
    proto = make_prototype("proto", o.states, first.dim, kind, o.self_loop);
  }

  ModelSet set;
  set.options = proto.options;
  for (const auto& p : phones) add_model(set, proto, p);
  ModelList list(set);
  if (!o.label.empty()) list.allow_unknown();
  std::vector<Utterance> data = o.data.load(set, list, "hmminit");

  std::vector<const io::ParamFile*> feats;
  for (const Utterance& u : data) feats.push_back(&u.feats);
  const GlobalStats g = global_stats(feats);
  flat_start(set, g, o.floor_fraction);
  // The floor: a -H file's macro (HInit's), else HCompV's -f, else none (HInit's -v)
  if (const auto f = macros.variance_floors.find("varFloor1"); f != macros.variance_floors.end()) {
    if (static_cast<int>(f->second.size()) != set.vecsize())
      throw Error("varFloor1 has " + std::to_string(f->second.size()) + " values, the models " + std::to_string(set.vecsize()));
    set.variance_floors["varFloor1"] = f->second;
  } else if (o.floor_fraction <= 0 || !(o.floor_given || o.flat)) {
    set.variance_floors.erase("varFloor1");
  }
  std::cerr << "hmminit: global mean and variance from " << g.frames << " frames of " << data.size() << " files\n";

  int kept = 0;
  if (!o.flat) {
    InitOptions io;
    io.max_iterations = o.max_iterations;
    io.convergence = o.convergence;
    io.min_examples = o.min_examples;
    io.min_variance = o.min_variance;
    for (std::size_t i = 0; i < set.models.size(); ++i) {
      const std::string& name = set.models[i].name;
      try {
        InitReport r = segmental_kmeans(set, static_cast<int>(i),
                                        segments_of(data, name, o.rounded_segments ? SegmentFrames::rounded : SegmentFrames::htk), io);
        for (const auto& w : r.warnings) cli::warn("hmminit", "warning: " + w);
        if (o.trace > 0)
          for (std::size_t k = 0; k < r.history.size(); ++k)
            std::fprintf(stderr, "hmminit: %s: iteration %zu: average log likelihood per segment %.5f, per frame %.6f\n", name.c_str(),
                         k + 1, r.per_segment[k], r.history[k]);
        std::fprintf(stderr, "hmminit: %s: %d segments, %lld frames, %d iterations (%d re-estimations), log likelihood per frame %.4f\n",
                     name.c_str(), r.segments, r.frames, r.iterations, r.updates, r.log_likelihood_per_frame);
      } catch (const Error& e) {
        if (!o.label.empty()) throw;  // the one phone asked for cannot be initialised
        cli::warn("hmminit", std::string("warning: ") + e.what() + "; it keeps the flat start");
        ++kept;
      }
    }
  }
  if (!o.out_name.empty()) set.models.front().name = o.out_name;

  std::filesystem::create_directories(o.out_dir);
  const std::string out = (std::filesystem::path(o.out_dir) / (o.label.empty() ? o.mmf_name : set.models.front().name)).string();
  if (!declared.empty()) set.options.kind = declared;
  if (o.label.empty()) {
    write_mmf(out, set);
  } else {
    ModelSet model = set;  // HInit's file: the model alone; its floor goes to vFloors
    model.variance_floors.clear();
    write_mmf(out, model);
  }
  if (auto* f = set.variance_floor()) {
    ModelSet floors;
    floors.options = set.options;
    floors.variance_floors["varFloor1"] = *f;
    write_file((std::filesystem::path(o.out_dir) / "vFloors").string(), format_mmf(floors));
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::fprintf(stderr, "hmminit: wrote %s: %zu models%s, %.2f s\n", out.c_str(), set.models.size(),
               kept ? (", " + std::to_string(kept) + " left at the flat start").c_str() : "", secs);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "Initial HMMs: HInit's segmental k-means per phone, or HCompV's flat start (--flat).\n"
      "Usage: hmminit [options] -S train.scp -M DIR {HMMLIST | -l PHONE [PROTO]}",
      "hmminit"};
  o.data.add_to(app);
  app.add_option("HMMLIST", o.list, "HMM list: initialise every model in it; with -l, the prototype (HInit's)")->type_name("FILE");
  app.add_option("-H", o.mmfs, "prototype or macro file (e.g. vFloors), repeatable")->type_name("FILE")->allow_extra_args(false);
  app.add_option("-M", o.out_dir, "output folder")->type_name("DIR")->required();
  app.add_option("-l", o.label, "initialise only this phone (from its segments)")->type_name("PHONE");
  app.add_option("-o", o.out_name, "name of the model written with -l")->type_name("NAME");
  app.add_option("--mmf", o.mmf_name, "file name of the MMF written for a list")->capture_default_str();
  app.add_option("--states", o.states, "emitting states of the prototype (without -H)")->capture_default_str()->check(CLI::Range(1, 100));
  app.add_option("--kind", o.kind, "parameter kind to write in the models [the data's, or the prototype's]");
  app.add_option("--self-loop", o.self_loop, "initial self-loop probability (without -H)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.99));
  app.add_flag("--flat", o.flat, "HCompV flat start: the global mean and variance everywhere");
  auto* f =
      app.add_option("-f", o.floor_fraction, "variance floor macro at this fraction of the global variance (HCompV's; default with --flat)")
          ->capture_default_str()
          ->check(CLI::Range(0.0, 1.0));
  app.add_option("-i", o.max_iterations, "maximum Viterbi iterations")->capture_default_str()->check(CLI::Range(0, 1000));
  app.add_option("-e", o.convergence.epsilon, "convergence: change of the average log likelihood per segment, summed in float (HInit's)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e30));
  app.add_flag("--exact-convergence", o.convergence.exact, "convergence: -e on the sum in double precision (not HInit's)");
  app.add_option("--rel-e", o.convergence.relative_epsilon, "convergence instead: relative change of the log likelihood per frame")
      ->check(CLI::Range(0.0, 1.0));
  app.add_flag("--rounded-segments", o.rounded_segments, "segments without the frame their label ends in (not HTK's)");
  app.add_option("-m", o.min_examples, "minimum examples of a phone")->capture_default_str()->check(CLI::Range(1, 1000000));
  app.add_option("-v", o.min_variance, "minimum variance where there is no varFloor1 (HInit's)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e30));
  app.add_option("-w", o.mix_floor, "mixture weight floor (HTK's; one Gaussian per state has weight 1)")->check(CLI::Range(0.0, 1e30));
  app.add_option("-T", o.trace, "trace level: 1 = each iteration of each phone")->capture_default_str();
  app.add_flag("-A", o.echo, "echo the command line to stderr");
  return cli::run(app, argc, argv, [&] {
    o.floor_given = f->count() > 0;
    return run(o, argc, argv);
  });
}
