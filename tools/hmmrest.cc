// SPDX-License-Identifier: GPL-3.0-or-later
// hmmrest — Baum-Welch re-estimation: HERest's embedded training, or HRest's isolated one.
//
// In:  models (-H, repeatable: an MMF and, e.g., vFloors), HTK feature files (-S) with their
//      labels (-I MLF or -L folder), an HMM list of the models to train.
// Out: -M DIR/<name of the first -H file>: the re-estimated MMF; with -s a statistics file
//      (HERest's: "index "name" examples occupancy-per-state", for clustering).
//
//   default     HERest: one pass over whole utterances, each aligned to its label sequence
//               by forward-backward (labels' times are ignored); -t f [i l] prunes.
//   --isolated  HRest: each listed phone re-estimated on its labelled segments alone (HTK's
//               frames, as in hmminit), in HRest's float arithmetic, until the average log
//               likelihood per segment (summed in float, as HRest decides) changes by less
//               than -e or -i passes (--exact-convergence: glossa's double precision
//               throughout; --rel-e: a relative rule per frame).
//               As HRest, the last argument may be the model file itself (-H then gives
//               macros, e.g. vFloors): its models are trained and DIR/<its name> holds them.
//   -p N (N>0)  accumulate this job's share (its own -S list) into DIR/HERN.acc, no update;
//   -p 0        merge the accumulator files given after the HMM list and update.
//   -j N        threads (up to 8 are used) sharing the utterances of this job; the model is
//               the same bytes for every N.
//   --chunk-size N  sums in chunks of N utterances (not eight of this job's list), which -p jobs
//               write apart and -p 0 sums in order: jobs over a list cut at multiples of N give
//               the bytes one job gives, for any number of jobs and threads.
//
// Reports per pass: log likelihood per frame, frames, utterances, seconds.
//
// Example:
//   hmmrest -H hmm0/hmmdefs -S train.scp -I train.mlf -M hmm1 -s hmm1/stats monophones
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli/cli.h"
#include "cli/train_options.h"
#include "glossa/hmm/mmf.h"
#include "glossa/hmm/reestimate.h"
#include "glossa/hmm/stats_file.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"

namespace {

using namespace glossa;
using namespace glossa::hmm;

struct Options {
  DataOptions data;
  UpdateSwitches update;
  BeamSwitch beam;
  std::vector<std::string> mmfs, rest;  // rest: HMMLIST [ACC...]
  std::string out_dir, stats, label;
  int part = -1, threads = 1, max_iterations = 20, trace = 0, chunk_size = 0;
  double mix_floor = 0;
  Convergence convergence;
  bool rounded_segments = false;
  bool isolated = false, echo = false;
};

// An HTK definition file starts with a macro (~o, ~h, ...) or <BEGINHMM>; an HMM list with a name.
bool is_definition(const std::string& text) {
  const std::size_t at = text.find_first_not_of(" \t\r\n");
  return at != std::string::npos && (text[at] == '~' || text[at] == '<');
}

void report(const UpdateReport& r) {
  for (const auto& k : r.kept) cli::warn("hmmrest", "warning: " + k);
  if (r.floored) cli::warn("hmmrest", std::to_string(r.floored) + " variance components raised to the floor");
}

int run(Options& o, int argc, char** argv) {
  if (o.echo) cli::echo_command_line(argc, argv);
  const auto started = std::chrono::steady_clock::now();
  if (o.rest.empty()) throw CLI::ValidationError("HMMLIST", "expected an HMM list");
  const std::string list_path = o.rest.front();
  const std::vector<std::string> acc_files(o.rest.begin() + 1, o.rest.end());
  if (!acc_files.empty() && o.part != 0) throw CLI::ValidationError("ACC", "accumulator files go with -p 0");
  if (o.part == 0 && acc_files.empty()) throw CLI::ValidationError("-p 0", "expected accumulator files after the HMM list");
  if (o.isolated && o.part >= 0) throw CLI::ValidationError("-p", "parallel jobs are for embedded training");

  auto seconds_since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  // HRest's call: the last argument is the model file (HTK definitions, not a list of names),
  // read once, after the -H files
  std::string model_text;
  if (o.isolated && o.rest.size() == 1)
    if (std::string text = read_file(list_path); is_definition(text)) model_text = std::move(text);
  const bool model_file = !model_text.empty();
  if (!model_file && o.mmfs.empty())
    throw CLI::ValidationError("-H", "expected the models' MMF (-H), or with --isolated the model file last");
  ModelSet set = read_mmfs(o.mmfs);
  const std::size_t own_models = set.models.size();  // the model file's come after these
  if (model_file) parse_mmf(model_text, list_path, set);
  if (o.isolated) set.require_single_gaussian("isolated re-estimation");
  std::fprintf(stderr, "hmmrest: read %zu models, %zu states in %.3f s\n", set.models.size(), set.states.size(), seconds_since(started));
  std::vector<HmmListEntry> names;
  if (model_file) {
    for (std::size_t k = own_models; k < set.models.size(); ++k) names.push_back({set.models[k].name, set.models[k].name});
  } else {
    names = read_hmm_list(list_path);
  }
  ModelList list(set, names);
  if (o.isolated && !o.label.empty()) list.allow_unknown();    // HRest -l reads only that phone's segments
  const auto pass_started = std::chrono::steady_clock::now();  // the pass: data and statistics
  UpdateOptions update = o.update.options();
  update.weight_floor = o.mix_floor * 1e-5;  // HERest's -w: a multiple of MINMIX
  const Beam beam = o.beam.beam();
  std::filesystem::create_directories(o.out_dir);
  const std::string out =
      (std::filesystem::path(o.out_dir) / std::filesystem::path(o.mmfs.empty() ? list_path : o.mmfs.front()).filename()).string();

  if (o.isolated) {
    std::vector<Utterance> data = o.data.load(set, list, "hmmrest");
    int failed = 0;
    for (int mi : list.models()) {
      const std::string name = set.models[mi].name;
      if (!o.label.empty() && name != o.label) continue;
      try {
        IsolatedReport r =
            isolated_reestimate(set, mi, segments_of(data, name, o.rounded_segments ? SegmentFrames::rounded : SegmentFrames::htk), update,
                                o.max_iterations, o.convergence, beam);
        for (const auto& w : r.warnings) cli::warn("hmmrest", "warning: " + w);
        if (o.trace > 0)
          for (std::size_t k = 0; k < r.history.size(); ++k)
            std::fprintf(stderr, "hmmrest: %s: iteration %zu: average log likelihood per segment %.5f, per frame %.6f\n", name.c_str(),
                         k + 1, r.per_segment[k], r.history[k]);
        std::fprintf(stderr, "hmmrest: %s: %d iterations (%s), log likelihood per frame %.4f over %lld frames\n", name.c_str(),
                     r.iterations, r.converged ? "converged" : "not converged", r.log_likelihood_per_frame, r.frames);
      } catch (const Error& e) {
        cli::warn("hmmrest", std::string("warning: ") + e.what() + "; not re-estimated");
        ++failed;
      }
    }
    if (model_file) {
      // HRest's output: the model file's models under its name, without the -H macros
      const std::string own = (std::filesystem::path(o.out_dir) / std::filesystem::path(list_path).filename()).string();
      ModelSet models = set;
      models.variance_floors.clear();
      write_mmf(own, models);
      std::fprintf(stderr, "hmmrest: wrote %s (%d phones not re-estimated), %.2f s\n", own.c_str(), failed,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
      return 0;
    }
    write_mmf(out, set);
    std::fprintf(stderr, "hmmrest: wrote %s (%d phones not re-estimated), %.2f s\n", out.c_str(), failed,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
    return 0;
  }

  Accumulators acc;
  std::vector<Accumulators> chunks;  // -p N --chunk-size: each chunk's, for the merge to sum in order
  if (o.part == 0) {
    // every chunk of every file, in the order given, summed in turn from the first
    bool first = true;
    for (const auto& f : acc_files)
      for (Accumulators& c : read_accumulator_chunks(f, set)) {
        if (first)
          acc = std::move(c);
        else
          acc.add(c);
        first = false;
      }
  } else {
    std::vector<Utterance> data = o.data.load(set, list, "hmmrest", false);  // read again one at a time
    std::vector<std::string> warnings;
    std::vector<double> per_utt;
    const bool keep = o.part > 0 && o.chunk_size > 0;
    chunks = accumulate_embedded_chunks(set, data, beam, o.threads, static_cast<std::size_t>(o.chunk_size), keep, warnings,
                                        o.trace > 0 ? &per_utt : nullptr);
    if (keep) {
      acc = Accumulators(set);
      for (const Accumulators& c : chunks) acc.add(c);  // for the report only
    } else {
      acc = std::move(chunks.front());
      chunks.clear();
    }
    for (const auto& w : warnings) cli::warn("hmmrest", "warning: " + w);
    for (std::size_t u = 0; u < per_utt.size(); ++u)
      if (!std::isnan(per_utt[u]))
        std::fprintf(stderr, "hmmrest: %s: %zu frames, log likelihood per frame %.6f\n", data[u].path.c_str(), data[u].frame_count,
                     per_utt[u] / static_cast<double>(data[u].frame_count));
  }
  const double secs = seconds_since(pass_started);
  if (acc.frames == 0) throw Error(o.data.script, "", "no utterance could be aligned; models not updated");
  std::fprintf(stderr, "hmmrest: log likelihood per frame %.6f over %lld frames, %lld utterances (%lld skipped), %.2f s (%.0f frames/s)\n",
               acc.log_likelihood / static_cast<double>(acc.frames), acc.frames, acc.utterances, acc.failed, secs,
               static_cast<double>(acc.frames) / std::max(secs, 1e-9));
  if (o.part > 0) {
    const std::string path = (std::filesystem::path(o.out_dir) / ("HER" + std::to_string(o.part) + ".acc")).string();
    std::vector<const Accumulators*> parts;
    for (const Accumulators& c : chunks) parts.push_back(&c);
    if (parts.empty()) parts.push_back(&acc);
    write_accumulators(path, parts);
    std::fprintf(stderr, "hmmrest: wrote %s (%zu chunks)\n", path.c_str(), parts.size());
    return 0;
  }
  if (!o.stats.empty()) write_stats_file(o.stats, set, list.models(), acc);
  report(update_models(set, acc, update));
  const auto writing = std::chrono::steady_clock::now();
  write_mmf(out, set);
  std::fprintf(stderr, "hmmrest: wrote %s in %.3f s\n", out.c_str(), seconds_since(writing));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "Baum-Welch re-estimation: HERest's embedded training, or HRest's isolated (--isolated).\n"
      "Usage: hmmrest [options] -H MMF -S train.scp -M DIR HMMLIST [ACC... with -p 0]\n"
      "       hmmrest --isolated [options] [-H macros] -S train.scp -M DIR {HMMLIST | HMMFILE}",
      "hmmrest"};
  o.data.add_to(app);
  o.update.add_to(app);
  o.beam.add_to(app);
  app.add_option("HMMLIST", o.rest, "HMM list, then with -p 0 the accumulator files; with --isolated also the model file (HRest's)")
      ->type_name("FILE")
      ->required();
  app.add_option("-H", o.mmfs, "model file (MMF), repeatable")->type_name("MMF")->allow_extra_args(false);
  app.add_option("-M", o.out_dir, "output folder")->type_name("DIR")->required();
  app.add_option("-s", o.stats, "write state occupancy statistics (HERest's format)")->type_name("FILE");
  app.add_option("-p", o.part, "parallel job: N > 0 writes DIR/HERN.acc; 0 merges ACC files")->check(CLI::Range(0, 100000));
  app.add_option("-j", o.threads, "threads")->capture_default_str()->check(CLI::Range(1, 256));
  app.add_option("--chunk-size", o.chunk_size,
                 "sum the statistics in chunks of N utterances, in order: -p jobs over a list cut at multiples of N give one job's bytes")
      ->check(CLI::Range(1, 100000000))
      ->type_name("N");
  app.add_flag("--isolated", o.isolated, "HRest: each phone on its own labelled segments");
  app.add_option("-l", o.label, "with --isolated: only this phone")->type_name("PHONE");
  app.add_option("-i", o.max_iterations, "with --isolated: maximum iterations")->capture_default_str()->check(CLI::Range(1, 1000));
  app.add_option("-e", o.convergence.epsilon,
                 "with --isolated: convergence, change of the average log likelihood per segment, summed in float (HRest's)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e30));
  app.add_flag("--exact-convergence", o.convergence.exact, "with --isolated: re-estimate and sum in double precision (not HRest's float)");
  app.add_option("--rel-e", o.convergence.relative_epsilon, "with --isolated: convergence instead by the relative change per frame")
      ->check(CLI::Range(0.0, 1.0));
  app.add_flag("--rounded-segments", o.rounded_segments, "with --isolated: segments without the frame their label ends in");
  app.add_option("-w", o.mix_floor, "mixture weight floor, in multiples of 1e-5 (HERest's MINMIX)")->check(CLI::Range(0.0, 10000.0));
  app.add_option("-T", o.trace, "trace level: 1 = each utterance (each iteration with --isolated)")->capture_default_str();
  app.add_flag("-A", o.echo, "echo the command line to stderr");
  return cli::run(app, argc, argv, [&] { return run(o, argc, argv); });
}
