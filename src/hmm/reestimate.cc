// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/reestimate.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>

#include "glossa/hmm/forward_backward.h"
#include "glossa/util/error.h"
#include "hrest_arithmetic.h"

namespace glossa::hmm {
namespace {

// Tries the beam, then wider ones; nullopt if no path survives any of them.
std::optional<double> with_beam(const ForwardBackward& fb, const io::ParamFile& f, std::size_t first, std::size_t last,
                                const std::vector<int>& models, const Beam& beam, Accumulators& acc) {
  double width = beam.width;
  for (;;) {
    if (auto ll = fb.accumulate(f, first, last, models, width, acc)) return ll;
    if (width <= 0 || beam.inc <= 0 || width + beam.inc > beam.limit) return std::nullopt;
    width += beam.inc;
  }
}

}  // namespace

Accumulators accumulate_embedded(const ModelSet& set, const std::vector<Utterance>& data, const Beam& beam, int threads,
                                 std::vector<std::string>& warnings, std::vector<double>* per_utterance) {
  return std::move(accumulate_embedded_chunks(set, data, beam, threads, 0, false, warnings, per_utterance).front());
}

std::vector<Accumulators> accumulate_embedded_chunks(const ModelSet& set, const std::vector<Utterance>& data, const Beam& beam, int threads,
                                                     std::size_t chunk_size, bool keep_chunks, std::vector<std::string>& warnings,
                                                     std::vector<double>* per_utterance) {
  const ForwardBackward fb(set, beam.kind);
  // The utterances fall into a fixed number of chunks, each accumulated in order and the chunks
  // summed in order, whatever the number of threads: floating-point sums then come out the same
  // with -j 1 and -j 8, so a model does not depend on the machine it was trained on. A chunk is
  // added to the total as soon as those before it are, and its storage serves the next chunk,
  // so one thread holds two accumulators, not one per chunk.
  // With chunk_size, the chunks are runs of that many utterances instead, the same wherever the
  // list was cut at multiples of it: -p jobs that keep their chunks apart (keep_chunks) and a
  // merge that sums them in order give one job's bytes.
  constexpr std::size_t kChunks = 8;
  const std::size_t chunks = chunk_size > 0 ? std::max<std::size_t>(1, (data.size() + chunk_size - 1) / chunk_size)
                                            : std::clamp<std::size_t>(data.size(), 1, kChunks);
  auto chunk_from = [&](std::size_t c) { return chunk_size > 0 ? std::min(data.size(), c * chunk_size) : data.size() * c / chunks; };
  const std::size_t jobs = std::clamp<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), 1, chunks);
  std::vector<std::vector<std::string>> notes(chunks);
  if (per_utterance) per_utterance->assign(data.size(), std::numeric_limits<double>::quiet_NaN());
  std::mutex lock;
  std::optional<Accumulators> total;
  std::vector<std::optional<Accumulators>> finished(chunks);  // done, waiting for the chunks before
  std::vector<Accumulators> spare;                            // merged storage, cleared for reuse
  std::size_t merged = 0;
  auto accumulate_chunk = [&](std::size_t c, Accumulators& acc) {
    io::ParamFile scratch;
    const std::size_t from = chunk_from(c), to = chunk_from(c + 1);
    for (std::size_t u = from; u < to; ++u) {
      const Utterance& x = data[u];
      const io::ParamFile& f = x.frames(scratch);
      std::optional<double> ll;
      try {
        ll = with_beam(fb, f, 0, f.frames(), x.models, beam, acc);
      } catch (const Error& e) {
        throw Error(x.path + ": " + e.what());
      }
      if (ll && per_utterance) (*per_utterance)[u] = *ll;  // each chunk writes its own slots
      if (!ll) {
        acc.failed += 1;
        notes[c].push_back(x.path + ": no alignment of its " + std::to_string(x.models.size()) + " labels to its " +
                           std::to_string(x.frame_count) + " frames" + (beam.width > 0 ? " within the beam" : "") + "; skipped");
      }
    }
  };
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;  // the first, rethrown once every thread has stopped
  auto work = [&] {
    for (std::size_t c; (c = next.fetch_add(1)) < chunks;) try {
        Accumulators acc;
        {
          std::lock_guard<std::mutex> g(lock);
          if (!spare.empty()) {
            acc = std::move(spare.back());
            spare.pop_back();
          }
        }
        if (acc.occ.empty()) acc = Accumulators(set);
        accumulate_chunk(c, acc);
        std::lock_guard<std::mutex> g(lock);
        finished[c] = std::move(acc);
        if (keep_chunks) continue;
        for (; merged < chunks && finished[merged]; ++merged) {
          if (!total) {
            total = std::move(finished[merged]);
          } else {
            total->add(*finished[merged]);
            finished[merged]->clear();
            spare.push_back(std::move(*finished[merged]));
          }
          finished[merged].reset();
        }
      } catch (...) {
        std::lock_guard<std::mutex> g(lock);
        if (!failure) failure = std::current_exception();
        next = chunks;
      }
  };
  if (jobs == 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (std::size_t j = 0; j < jobs; ++j) pool.emplace_back(work);
    for (auto& t : pool) t.join();
  }
  if (failure) std::rethrow_exception(failure);
  for (auto& n : notes) warnings.insert(warnings.end(), n.begin(), n.end());
  std::vector<Accumulators> out;
  if (keep_chunks) {
    for (auto& f : finished) out.push_back(std::move(*f));
  } else {
    out.push_back(std::move(*total));
  }
  return out;
}

IsolatedReport isolated_reestimate(ModelSet& set, int model, const std::vector<Segment>& segments, const UpdateOptions& update,
                                   int max_iterations, const Convergence& convergence, const Beam& beam) {
  IsolatedReport r;
  const Model& m = set.models[model];
  const int need = std::max(1, static_cast<int>(m.states.size()));  // HRest: a frame per emitting state
  std::vector<Segment> usable;
  for (const Segment& s : segments) {
    if (static_cast<int>(s.length()) < need)
      r.warnings.push_back(s.where + ": segment of " + std::to_string(s.length()) + " frames is shorter than the " + std::to_string(need) +
                           " model " + m.name + " needs: skipped");
    else
      usable.push_back(s);
  }
  if (static_cast<int>(usable.size()) < update.min_examples)
    throw Error("phone " + m.name + ": " + std::to_string(usable.size()) + " usable examples, fewer than the " +
                std::to_string(update.min_examples) + " required (-m)");
  // HRest's own arithmetic where a run is HRest's: its convergence test, no beam, no floors HRest lacks
  if (!convergence.exact && !(convergence.relative_epsilon > 0) && !(beam.width > 0) && update.trans_floor == 0 &&
      update.min_occupancy == 0) {
    IsolatedReport h = hrest_reestimate(set, model, usable, update, max_iterations, convergence);
    h.warnings.insert(h.warnings.begin(), r.warnings.begin(), r.warnings.end());
    return h;
  }
  const std::vector<int> seq{model};
  ConvergenceTest test(convergence);
  for (int it = 1; it <= max_iterations; ++it) {
    const ForwardBackward fb(set, beam.kind);
    Accumulators acc(set);
    for (const Segment& s : usable) {
      const double before = acc.log_likelihood;
      if (with_beam(fb, *s.feats, s.first, s.last, seq, beam, acc))
        test.add_segment(acc.log_likelihood - before);
      else
        acc.failed += 1;
    }
    if (acc.frames == 0) throw Error("phone " + m.name + ": no segment aligns to the model");
    update_models(set, acc, update);
    r.iterations = it;
    r.frames = acc.frames;
    r.log_likelihood_per_frame = acc.log_likelihood / static_cast<double>(acc.frames);
    r.history.push_back(r.log_likelihood_per_frame);
    // HRest: the average log likelihood per segment used (and it updates on the converged pass too)
    r.converged = test.end_pass(acc.utterances, r.log_likelihood_per_frame);
    r.per_segment.push_back(test.average());
    if (r.converged) break;
  }
  return r;
}

}  // namespace glossa::hmm
