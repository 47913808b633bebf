// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/recogniser.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "glossa/util/error.h"

namespace glossa::hmm {
namespace {

constexpr double kLZero = -1.0e10;   // HTK's log zero
constexpr double kLSmall = -0.5e10;  // below it, a token is none

struct Token {
  double like = kLZero;
  float lm = 0;    // language model log probability since the last word end, unscaled
  int path = -1;   // the last word end's record
  int align = -1;  // with -f/-m: the last state or model record since that word end
};

struct Path {
  int node;
  std::size_t frame;
  double like;
  float lm;
  int prev;
  int align;  // the records of the word it ends (HRec's path->align)
};

// HRec's Align: where a token entered an emitting state (state > 1, at frame: the frame's
// index) or left a model (state -1, frame: the frames done), and its log likelihood then
// without the language model since the last word end
struct AlignRecord {
  int node;
  int state;
  std::size_t frame;
  double like;
  int prev;
};

}  // namespace

Recogniser::Recogniser(const ModelSet& set, const ModelList& list, const WordNetwork& net, const Dictionary& dict, const std::string& where,
                       ContextExpansion expansion, const PhoneContexts* contexts)
    : set_(set) {
  check_recognition_network(net, where);
  for (const State& st : set.states) {  // each state's Gaussian ready for many frames
    gconst_.push_back(st.gconst());
    for (std::size_t d = 0; d < st.var.size(); ++d) {
      mean_.push_back(st.mean[d]);
      inv_var_.push_back(1.0 / st.var[d]);
    }
  }
  for (const Transitions& t : set.transitions) {
    std::vector<double> la(t.a.size());
    for (std::size_t k = 0; k < la.size(); ++k) la[k] = t.a[k] > 0 ? std::log(t.a[k]) : kLZero;
    log_a_.push_back(std::move(la));
  }
  net_ = expand_network(set, list, net, dict, expansion, contexts, where);
  // token slots: a model's entry state and its emitting states
  int slots = 0;
  for (const Node& n : net_.nodes) {
    offset_.push_back(slots);
    if (n.model >= 0) slots += static_cast<int>(set.models[static_cast<std::size_t>(n.model)].states.size()) + 1;
  }
  // word ends and tee models pass tokens on in the frame they arrive: an order in which each
  // comes after those that lead into it (a loop among them, an arc back, is taken next frame)
  auto tr0 = [&](int k) { return net_.nodes[static_cast<std::size_t>(k)].model < 0 || net_.nodes[static_cast<std::size_t>(k)].tee; };
  std::vector<int> state(net_.nodes.size(), 0), post;
  std::vector<std::pair<int, std::size_t>> stack;  // a depth-first walk without recursion
  for (std::size_t root = 0; root < net_.nodes.size(); ++root) {
    if (!tr0(static_cast<int>(root)) || state[root] != 0) continue;
    stack.push_back({static_cast<int>(root), 0});
    state[root] = 1;
    while (!stack.empty()) {
      auto& [k, next] = stack.back();
      const std::vector<Link>& links = net_.nodes[static_cast<std::size_t>(k)].links;
      if (next < links.size()) {
        const int to = links[next++].to;
        if (tr0(to) && state[static_cast<std::size_t>(to)] == 0) {
          state[static_cast<std::size_t>(to)] = 1;
          stack.push_back({to, 0});
        }
        continue;
      }
      state[static_cast<std::size_t>(k)] = 2;
      post.push_back(k);
      stack.pop_back();
    }
  }
  tr0_.assign(post.rbegin(), post.rend());
}

double Recogniser::log_density(int state, const float* x) const {
  const std::size_t D = static_cast<std::size_t>(set_.vecsize()), at = static_cast<std::size_t>(state) * D;
  const double* mu = &mean_[at];
  const double* iv = &inv_var_[at];
  double q = 0;
  for (std::size_t d = 0; d < D; ++d) {
    const double e = x[d] - mu[d];
    q += e * e * iv[d];
  }
  return -0.5 * (gconst_[static_cast<std::size_t>(state)] + q);
}

std::size_t Recogniser::links() const {
  std::size_t n = 0;
  for (const Node& k : net_.nodes) n += k.links.size();
  return n;
}

std::optional<Recognition> Recogniser::recognise(const io::ParamFile& feats, const RecogniserOptions& o) const {
  for (double beam = o.beam;;) {
    if (auto r = pass(feats, o, beam)) return r;
    if (!(o.beam > 0) || !(o.beam_inc > 0) || beam + o.beam_inc > o.beam_limit) return std::nullopt;
    beam += o.beam_inc;
  }
}

std::optional<Recognition> Recogniser::pass(const io::ParamFile& feats, const RecogniserOptions& o, double beam) const {
  const std::size_t T = feats.frames(), K = net_.nodes.size();
  const double gen_beam = beam > 0 ? beam : -kLZero, word_beam = o.word_beam > 0 ? o.word_beam : -kLZero;
  std::vector<Token> tok(static_cast<std::size_t>(offset_.empty() ? 0 : offset_.back()) + 64);
  {
    std::size_t slots = 0;
    for (std::size_t k = 0; k < K; ++k)
      if (net_.nodes[k].model >= 0)
        slots = static_cast<std::size_t>(offset_[k]) + set_.models[static_cast<std::size_t>(net_.nodes[k].model)].states.size() + 1;
    tok.assign(slots, Token{});
  }
  std::vector<Token> exit(K), entry(K);  // a word end's entry; a model's exit (its entry is its slot 0)
  std::vector<double> max(K, kLZero);
  std::vector<char> active(K, 0);
  std::vector<int> models;  // the active models
  std::vector<Path> paths;
  std::vector<AlignRecord> aligns;
  auto record = [&](Token& t, int node, int state, std::size_t frame, double like) {
    aligns.push_back({node, state, frame, like, t.align});
    t.align = static_cast<int>(aligns.size()) - 1;
  };
  // HRec's LikeToWord: a model's best scaled way straight into a word end, for the word-end beam
  std::vector<double> wdlk(K, kLZero);
  std::function<double(int)> to_word = [&](int k) {
    double best = kLZero;
    for (const Link& l : net_.nodes[static_cast<std::size_t>(k)].links) {
      const Node& d = net_.nodes[static_cast<std::size_t>(l.to)];
      double like = l.lm * o.lm_scale;
      if (like <= best) continue;
      if (d.model < 0) {
        best = like;
      } else if (d.tee) {
        const Model& m = set_.models[static_cast<std::size_t>(d.model)];
        const int N = static_cast<int>(m.states.size()) + 2;
        like += log_a_[static_cast<std::size_t>(m.trans)][static_cast<std::size_t>(N - 1)] + to_word(l.to);
        best = std::max(best, like);
      }
    }
    return best;
  };
  for (std::size_t k = 0; k < K; ++k)
    if (net_.nodes[k].model >= 0) wdlk[k] = to_word(static_cast<int>(k));

  double gen_thresh = kLSmall, word_thresh = kLSmall;
  Token final_tok;
  auto activate = [&](int k) {
    if (active[static_cast<std::size_t>(k)]) return;
    active[static_cast<std::size_t>(k)] = 1;
    if (net_.nodes[static_cast<std::size_t>(k)].model >= 0) {
      const std::size_t n = set_.models[static_cast<std::size_t>(net_.nodes[static_cast<std::size_t>(k)].model)].states.size() + 1;
      std::fill_n(tok.begin() + offset_[static_cast<std::size_t>(k)], n, Token{});
      exit[static_cast<std::size_t>(k)] = Token{};
      models.push_back(k);
    }
    max[static_cast<std::size_t>(k)] = kLZero;
  };
  auto enter = [&](int k, const Token& t) {  // SetEntryState
    activate(k);
    Token& e = net_.nodes[static_cast<std::size_t>(k)].model >= 0 ? tok[static_cast<std::size_t>(offset_[static_cast<std::size_t>(k)])]
                                                                  : entry[static_cast<std::size_t>(k)];
    if (t.like > e.like) e = t;
    max[static_cast<std::size_t>(k)] = std::max(max[static_cast<std::size_t>(k)], e.like);
  };
  auto propagate = [&](int k, Token t) {  // a token leaving node k along its arcs
    if (!(t.like > gen_thresh)) return;
    for (const Link& l : net_.nodes[static_cast<std::size_t>(k)].links) {
      Token x = t;
      x.like = t.like + l.lm * o.lm_scale;
      x.lm = t.lm + l.lm;
      if (x.like > gen_thresh) enter(l.to, x);
    }
  };
  // the external pass: word ends record and pass on, tee models pass their entries through,
  // in the network's order; frame is the number of frames done
  auto external = [&](std::size_t frame) {
    for (int k : tr0_) {
      const Node& n = net_.nodes[static_cast<std::size_t>(k)];
      if (!active[static_cast<std::size_t>(k)]) continue;
      if (max[static_cast<std::size_t>(k)] < gen_thresh && n.model >= 0) continue;  // pruned with the models
      Token t;
      if (n.model < 0) {
        t = entry[static_cast<std::size_t>(k)];
        if (!(t.like > kLSmall)) continue;
        if (n.pron) {
          t.like += o.penalty + n.pron->log_prob() * o.pron_scale;
          paths.push_back({k, frame, t.like, t.lm, t.path, t.align});
          t.path = static_cast<int>(paths.size()) - 1;
          t.lm = 0;
          t.align = -1;
        }
        if (t.like < word_thresh) continue;
        if (n.ends && t.like > gen_thresh && t.like > final_tok.like) final_tok = t;
      } else {  // a tee model: its exit, or its entry straight through
        const Model& m = set_.models[static_cast<std::size_t>(n.model)];
        const std::size_t N = m.states.size() + 2;
        Token through = tok[static_cast<std::size_t>(offset_[static_cast<std::size_t>(k)])];
        through.like += log_a_[static_cast<std::size_t>(m.trans)][N - 1];
        t = exit[static_cast<std::size_t>(k)];
        if (through.like > t.like) t = through;
        if (o.models && t.like > kLSmall) record(t, k, -1, frame, t.like - t.lm * o.lm_scale);
        exit[static_cast<std::size_t>(k)] = t;
      }
      propagate(k, t);
    }
  };

  for (int k : net_.starts) enter(k, Token{0.0, 0.0f, -1, -1});
  external(0);
  double actives = 0;
  for (std::size_t t = 0; t < T; ++t) {
    const float* x = feats.frame(t);
    // HVite -u: only the most likely models go on
    if (o.max_models > 0 && static_cast<int>(models.size()) > o.max_models) {
      std::vector<double> m;
      for (int k : models) m.push_back(max[static_cast<std::size_t>(k)]);
      std::nth_element(m.begin(), m.begin() + o.max_models, m.end(), std::greater<>());
      const double thresh = m[static_cast<std::size_t>(o.max_models)];
      if (thresh > kLSmall)
        for (int k : models)
          if (max[static_cast<std::size_t>(k)] < thresh) active[static_cast<std::size_t>(k)] = 0;
    }
    // pass 1: inside the models
    double gen_max = kLZero, word_max = kLZero;
    for (int k : models) {
      if (!active[static_cast<std::size_t>(k)]) continue;
      const Node& n = net_.nodes[static_cast<std::size_t>(k)];
      const Model& m = set_.models[static_cast<std::size_t>(n.model)];
      const int S = static_cast<int>(m.states.size()), N = S + 2;
      const std::vector<double>& la = log_a_[static_cast<std::size_t>(m.trans)];
      Token* s = &tok[static_cast<std::size_t>(offset_[static_cast<std::size_t>(k)])];  // s[0] HTK's state 1, s[i - 1] state i
      Token fresh[64];
      double best = kLZero;
      for (int j = 2; j < N; ++j) {
        Token r;
        bool any = false;
        for (int i = 1; i < N; ++i) {  // the entry and every emitting state
          const double a = la[static_cast<std::size_t>((i - 1) * N + (j - 1))];
          if (!(a > kLSmall)) continue;
          const double v = s[i - 1].like + a;
          if (!any || v > r.like) r = s[i - 1], r.like = v, any = true;
        }
        if (any && r.like > gen_thresh) {
          const double outp = log_density(m.states[static_cast<std::size_t>(j - 2)], x);
          r.like += outp;
          best = std::max(best, r.like);
          if (o.states &&
              (r.align < 0 || aligns[static_cast<std::size_t>(r.align)].state != j || aligns[static_cast<std::size_t>(r.align)].node != k))
            record(r, k, j, t, r.like - outp - r.lm * o.lm_scale);
        } else {
          r = Token{};
        }
        fresh[j - 1] = r;
      }
      s[0] = Token{};
      for (int j = 2; j < N; ++j) s[j - 1] = fresh[j - 1];
      max[static_cast<std::size_t>(k)] = best;
      gen_max = std::max(gen_max, best);
      Token e;
      bool any = false;
      for (int i = 2; i < N; ++i) {
        const double a = la[static_cast<std::size_t>((i - 1) * N + (N - 1))];
        if (!(a > kLSmall)) continue;
        const double v = s[i - 1].like + a;
        if (!any || v > e.like) e = s[i - 1], e.like = v, any = true;
      }
      if (!(e.like > kLSmall)) e = Token{};
      if (o.models && !n.tee && e.like > kLSmall) record(e, k, -1, t + 1, e.like - e.lm * o.lm_scale);
      exit[static_cast<std::size_t>(k)] = e;
      if (e.like > kLSmall) word_max = std::max(word_max, e.like + wdlk[static_cast<std::size_t>(k)]);
    }
    // word ends start the frame empty
    for (int k : tr0_)
      if (net_.nodes[static_cast<std::size_t>(k)].model < 0) {
        entry[static_cast<std::size_t>(k)] = Token{};
        active[static_cast<std::size_t>(k)] = 0;
        max[static_cast<std::size_t>(k)] = kLZero;
      }
    word_thresh = std::max(word_max - word_beam, kLSmall);
    gen_thresh = std::max(gen_max - gen_beam, kLSmall);
    final_tok = Token{};
    // pass 2: models below the beam dropped, the others' tokens out
    std::vector<int> kept;
    for (int k : models) {
      if (!active[static_cast<std::size_t>(k)] || max[static_cast<std::size_t>(k)] < gen_thresh) {
        active[static_cast<std::size_t>(k)] = 0;
        continue;
      }
      kept.push_back(k);
    }
    models = std::move(kept);
    for (std::size_t q = 0, n = models.size(); q < n; ++q) {
      const int k = models[q];
      if (!net_.nodes[static_cast<std::size_t>(k)].tee) propagate(k, exit[static_cast<std::size_t>(k)]);
    }
    external(t + 1);
    actives += static_cast<double>(models.size());
  }
  if (!(final_tok.like > kLSmall)) return std::nullopt;
  Recognition r;
  r.log_likelihood = final_tok.like;
  r.beam = beam;
  r.active = T > 0 ? actives / static_cast<double>(T) : 0;
  // HRec's LatFromPaths: a word's records, newest first, into states (each from its entry to the
  // next record) and models (exit to exit; the first from the word before), in time order
  auto segments_of = [&](const Path& p, const Path* before) {
    std::vector<AlignedSegment> out;
    auto name = [&](const AlignRecord& a) {
      return set_.models[static_cast<std::size_t>(net_.nodes[static_cast<std::size_t>(a.node)].model)].name;
    };
    std::size_t frame = p.frame;
    double like = p.like - p.lm * o.lm_scale - o.penalty;
    const AlignRecord* pr = nullptr;  // the model exit waiting for its start
    for (int i = p.align; i >= 0; i = aligns[static_cast<std::size_t>(i)].prev) {
      const AlignRecord& a = aligns[static_cast<std::size_t>(i)];
      if (a.state < 0) {
        if (!pr) {
          pr = &a;
          continue;
        }
        out.push_back({name(*pr), -1, pr->frame - a.frame, pr->like - a.like});
        pr = &a;
      } else {
        out.push_back({name(a), a.state, frame - a.frame, like - a.like});
        frame = a.frame;
      }
      like = a.like;
    }
    if (pr) out.push_back({name(*pr), -1, pr->frame - (before ? before->frame : 0), pr->like - (before ? before->like : 0.0)});
    std::reverse(out.begin(), out.end());
    return out;
  };
  std::vector<const Path*> chain;
  for (int p = final_tok.path; p >= 0; p = paths[static_cast<std::size_t>(p)].prev) chain.push_back(&paths[static_cast<std::size_t>(p)]);
  std::reverse(chain.begin(), chain.end());
  const Path* before = nullptr;
  for (const Path* p : chain) {
    const Node& n = net_.nodes[static_cast<std::size_t>(p->node)];
    r.lm += p->lm;
    RecognisedWord w;
    w.word = n.word;
    w.output = n.pron->output;
    w.start = before ? before->frame : 0;
    w.end = p->frame;
    w.score = p->like - (before ? before->like : 0.0);
    w.lm = p->lm * o.lm_scale + o.penalty;
    if (p->align >= 0) w.segments = segments_of(*p, before);
    r.words.push_back(std::move(w));
    before = p;
  }
  r.lm += final_tok.lm;
  return r;
}

}  // namespace glossa::hmm
