// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/recogniser.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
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

// HRec's RelToken (N-best): a token of a set, its log likelihood relative to the set's best
struct Rel {
  float like = 0;  // single precision, as HRec keeps it
  float lm = 0;
  int path = -1;
};

// A word end's record (HRec's Path), with, for N-best, the other word histories the tokens
// arriving there had (HRec's NxtPath: the alternatives [alt, alt + alts) of the list)
struct Path {
  int node;
  std::size_t frame;
  double like;
  float lm;
  int prev;
  int align;  // the records of the word it ends (HRec's path->align)
  std::uint32_t alt = 0, alts = 0;
};
struct Alternative {
  double like;
  float lm;
  int prev;
};

// Token sets (HRec's TokenSet), N-best: each place's best token and, with n > 0, up to n
// relative tokens, the best first (its own), one per word history; with n = 0 the token alone
class TokenSets {
 public:
  TokenSets(std::size_t places, int n) : n_(n), tok_(places), count_(places, n > 0 ? 1 : 0), rel_(places * static_cast<std::size_t>(n)) {}
  Token& tok(std::size_t i) { return tok_[i]; }
  int& count(std::size_t i) { return count_[i]; }
  Rel* rel(std::size_t i) { return rel_.data() + i * static_cast<std::size_t>(n_); }
  void reset(std::size_t i) {  // no token (AttachInst)
    tok_[i] = Token{};
    if (n_ == 0) return;
    count_[i] = 1;
    rel(i)[0] = Rel{};
  }
  void copy(std::size_t i, const Token& t, const Rel* r, int count) {
    tok_[i] = t;
    if (n_ == 0) return;
    count_[i] = count;
    std::copy(r, r + count, rel(i));
  }

 private:
  int n_;
  std::vector<Token> tok_;
  std::vector<int> count_;
  std::vector<Rel> rel_;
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

// HRec's CreateLattice: the end a record of its own whose alternatives are the other tokens of
// the set that reached it; a node per record (numbered depth first from the end, as MarkPaths
// does; 0 the start) and an arc from each record a token came from (LatFromPaths).
WordLattice lattice_of(const std::vector<Recogniser::Node>& nodes, std::vector<Path>& paths, std::vector<Alternative>& alternatives,
                       const Token& final_tok, const Rel* final_rel, int final_n, std::size_t T, const LatticeScales& scales) {
  Path end{-1, T, final_tok.like, final_tok.lm, final_tok.path, -1};
  end.alt = static_cast<std::uint32_t>(alternatives.size());
  for (int q = 1; q < final_n; ++q)
    alternatives.push_back({final_tok.like + static_cast<double>(final_rel[q].like), final_rel[q].lm, final_rel[q].path});
  end.alts = static_cast<std::uint32_t>(alternatives.size() - end.alt);
  paths.push_back(end);
  const int last = static_cast<int>(paths.size()) - 1;
  // numbered in HRec's order (MarkPaths: depth first, a record before those it came from)
  // without recursion: an utterance's chain of words can be long
  std::vector<int> node_of(paths.size(), -1);
  int nn = 1;
  for (std::vector<int> stack{last}; !stack.empty();) {
    const int p = stack.back();
    stack.pop_back();
    if (node_of[static_cast<std::size_t>(p)] >= 0) continue;
    node_of[static_cast<std::size_t>(p)] = nn++;
    const Path& x = paths[static_cast<std::size_t>(p)];
    for (std::size_t a = x.alt + std::size_t{x.alts}; a-- > x.alt;)
      if (alternatives[a].prev >= 0) stack.push_back(alternatives[a].prev);
    if (x.prev >= 0) stack.push_back(x.prev);
  }
  WordLattice lat;
  lat.scales = scales;
  lat.nodes.resize(static_cast<std::size_t>(nn));
  std::vector<bool> filled(static_cast<std::size_t>(nn), false);
  for (std::vector<int> stack{last}; !stack.empty();) {
    const int p = stack.back();
    stack.pop_back();
    const std::size_t e = static_cast<std::size_t>(node_of[static_cast<std::size_t>(p)]);
    if (filled[e]) continue;
    filled[e] = true;
    const Path& x = paths[static_cast<std::size_t>(p)];
    const Recogniser::Node* word = x.node >= 0 ? &nodes[static_cast<std::size_t>(x.node)] : nullptr;
    WordLattice::Node& ne = lat.nodes[e];
    ne.frame = x.frame;
    ne.score = x.like;
    if (word) {
      ne.word = word->word;
      ne.output = word->pron->output;
      ne.pron = word->pron_number;
    } else {
      ne.pron = 0;
    }
    const float pron = word ? static_cast<float>(word->pron->log_prob()) : 0.0f;
    auto arc = [&](double like, float lm, int prev) {
      const int ns = prev >= 0 ? node_of[static_cast<std::size_t>(prev)] : 0;
      const double prlk = prev >= 0 ? paths[static_cast<std::size_t>(prev)].like : 0.0;
      lat.arcs.push_back({ns, static_cast<int>(e), scales.acoustic(like, prlk, lm, pron, word != nullptr), lm, pron});
      if (prev >= 0) stack.push_back(prev);
    };
    arc(x.like, x.lm, x.prev);
    for (std::size_t a = x.alt; a < x.alt + x.alts; ++a) arc(alternatives[a].like, alternatives[a].lm, alternatives[a].prev);
  }
  return lat;
}

}  // namespace

Recogniser::Recogniser(const ModelSet& set, const ModelList& list, const WordNetwork& net, const Dictionary& dict, const std::string& where,
                       ContextExpansion expansion, const PhoneContexts* contexts)
    : set_(set), output_(set) {
  check_recognition_network(net, where);
  // HVite's numbers are single precision (HTK's Vector and LogFloat): the output probabilities
  // (HviteOutput), the transitions' logs; a token's log likelihood is a double to which they are added
  for (const Transitions& t : set.transitions) {
    std::vector<double> la(t.a.size());
    for (std::size_t k = 0; k < la.size(); ++k)
      la[k] = t.a[k] > 0 ? static_cast<double>(static_cast<float>(std::log(static_cast<double>(static_cast<float>(t.a[k]))))) : kLZero;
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
  const int NR = o.tokens > 1 ? o.tokens : 0;  // relative tokens per set (0: one token, no sets)
  const float lm_scale = static_cast<float>(o.lm_scale), penalty = static_cast<float>(o.penalty),
              pron_scale = static_cast<float>(o.pron_scale);
  auto scaled = [&](float lm) { return static_cast<double>(lm * lm_scale); };  // HTK's product, in floats
  const LatticeScales scales{lm_scale, penalty, pron_scale};
  std::size_t slots = 0;
  for (std::size_t k = 0; k < K; ++k)
    if (net_.nodes[k].model >= 0)
      slots = static_cast<std::size_t>(offset_[k]) + set_.models[static_cast<std::size_t>(net_.nodes[k].model)].states.size() + 1;
  // a model's states (its entry is its slot 0); a model's exit; a word end's entry
  TokenSets tok(slots, NR), exit(K, NR), entry(K, NR);
  TokenSets scratch(64 + 2, NR);  // a model's new states; a token on its way; the network's end
  const std::size_t moving = 64, final_set = 65;
  std::vector<double> max(K, kLZero);
  std::vector<char> active(K, 0);
  std::vector<int> models;     // the active models
  std::vector<int> word_ends;  // the active word ends
  std::vector<Path> paths;
  std::vector<Alternative> alternatives;
  std::vector<AlignRecord> aligns;
  auto record = [&](Token& t, int node, int state, std::size_t frame, double like) {
    aligns.push_back({node, state, frame, like, t.align});
    t.align = static_cast<int>(aligns.size()) - 1;
  };
  // HRec's TokSetMerge: the set at (res, i) takes the token cmp and its set src; with N-best,
  // the best tokens of both, one per last word (the word end a token last passed), down to
  // n_thresh. Without, the better token.
  double n_thresh = kLSmall;
  std::vector<int> aux(K, 0);  // a word end's place + 1 in the set being merged into
  std::vector<Rel> swap(static_cast<std::size_t>(NR));
  std::vector<int> marked;  // the word ends whose aux is set
  auto last_word = [&](int path) { return path >= 0 ? paths[static_cast<std::size_t>(path)].node : -1; };
  auto merge_sets = [&](TokenSets& res, std::size_t i, const Token& cmp, const Rel* src, int src_n) {
    Token& best = res.tok(i);
    int& n = res.count(i);
    Rel* r = res.rel(i);
    Token other;  // the set of the two that is not kept as the base
    const Rel* other_rel = nullptr;
    int other_n = 0;
    if (cmp.like >= best.like) {
      if (!(cmp.like > n_thresh)) return;
      if (best.like > n_thresh) {
        other = best;
        std::copy(r, r + n, swap.begin());
        other_rel = swap.data();
        other_n = n;
        res.copy(i, cmp, src, src_n);
      } else {
        res.copy(i, cmp, src, src_n);
        return;
      }
    } else {
      if (!(cmp.like > n_thresh)) return;
      other = cmp;
      other_rel = src;
      other_n = src_n;
    }
    const float diff = static_cast<float>(best.like - other.like);  // HRec's are floats
    int null = 0;
    marked.clear();
    for (int k = 0; k < n; ++k) {
      const int w = last_word(r[k].path);
      if (w < 0) {
        null = k + 1;
      } else {
        aux[static_cast<std::size_t>(w)] = k + 1;
        marked.push_back(w);
      }
    }
    const float limit = static_cast<float>(n_thresh - other.like);
    for (int k = 0; k < other_n; ++k) {
      const Rel& cur = other_rel[k];
      if (cur.like < limit) break;
      const int w = last_word(cur.path);
      const int at = w < 0 ? null : aux[static_cast<std::size_t>(w)];
      const float like = cur.like - diff;
      int m = -1;
      if (at != 0)
        for (int q = at - 1; q < n; ++q)
          if (last_word(r[q].path) == w) {
            m = q;
            break;
          }
      if (m < 0) {
        if (n < NR) {
          m = n++;
          r[m] = Rel{static_cast<float>(kLZero), 0, -1};
        } else {
          m = n - 1;
        }
      }
      if (like > r[m].like) {
        for (--m; like > r[m].like; --m) r[m + 1] = r[m];
        ++m;
        r[m] = {like, cur.lm, cur.path};
      }
    }
    for (int w : marked) aux[static_cast<std::size_t>(w)] = 0;
  };
  auto merge = [&](TokenSets& res, std::size_t i, const Token& cmp, const Rel* src, int src_n) {
    if (NR > 0) return merge_sets(res, i, cmp, src, src_n);
    if (cmp.like > res.tok(i).like) res.tok(i) = cmp;
  };
  // HRec's LikeToWord: a model's best scaled way straight into a word end, for the word-end beam
  std::vector<double> wdlk(K, kLZero);
  std::function<double(int)> to_word = [&](int k) {
    double best = kLZero;
    for (const Link& l : net_.nodes[static_cast<std::size_t>(k)].links) {
      const Node& d = net_.nodes[static_cast<std::size_t>(l.to)];
      double like = scaled(l.lm);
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

  // each state's output probability once a frame, however many models share it (HRec's PreComp)
  std::vector<double> outputs(set_.states.size());
  std::vector<std::size_t> output_frame(set_.states.size(), static_cast<std::size_t>(-1));
  auto output = [&](int state, std::size_t frame, const float* x) {
    const std::size_t q = static_cast<std::size_t>(state);
    if (output_frame[q] != frame) outputs[q] = output_.log_output(state, x), output_frame[q] = frame;
    return outputs[q];
  };

  double gen_thresh = kLSmall, word_thresh = kLSmall;
  scratch.reset(final_set);
  auto activate = [&](int k) {
    if (active[static_cast<std::size_t>(k)]) return;
    active[static_cast<std::size_t>(k)] = 1;
    if (net_.nodes[static_cast<std::size_t>(k)].model >= 0) {
      const std::size_t n = set_.models[static_cast<std::size_t>(net_.nodes[static_cast<std::size_t>(k)].model)].states.size() + 1;
      for (std::size_t i = 0; i < n; ++i) tok.reset(static_cast<std::size_t>(offset_[static_cast<std::size_t>(k)]) + i);
      exit.reset(static_cast<std::size_t>(k));
      models.push_back(k);
    } else {
      entry.reset(static_cast<std::size_t>(k));
      word_ends.push_back(k);
    }
    max[static_cast<std::size_t>(k)] = kLZero;
  };
  auto enter = [&](int k, const Token& t, const Rel* r, int n) {  // SetEntryState
    activate(k);
    const bool model = net_.nodes[static_cast<std::size_t>(k)].model >= 0;
    TokenSets& sets = model ? tok : entry;
    const std::size_t i = model ? static_cast<std::size_t>(offset_[static_cast<std::size_t>(k)]) : static_cast<std::size_t>(k);
    merge(sets, i, t, r, n);
    max[static_cast<std::size_t>(k)] = std::max(max[static_cast<std::size_t>(k)], sets.tok(i).like);
  };
  // a token set leaving node k along its arcs (each relative token's language model too)
  auto propagate = [&](int k, Token t, const Rel* r, int n) {
    if (!(t.like > gen_thresh)) return;
    Rel* x = scratch.rel(moving);
    for (const Link& l : net_.nodes[static_cast<std::size_t>(k)].links) {
      Token y = t;
      y.like = t.like + scaled(l.lm);
      y.lm = t.lm + l.lm;
      for (int q = 0; q < n; ++q) x[q] = {r[q].like, r[q].lm + l.lm, r[q].path};
      if (y.like > gen_thresh) enter(l.to, y, x, n);
    }
  };
  // the external pass: word ends record and pass on, tee models pass their entries through,
  // in the network's order; frame is the number of frames done
  std::vector<Rel> out_rel(static_cast<std::size_t>(std::max(NR, 1)));
  auto external = [&](std::size_t frame) {
    for (int k : tr0_) {
      const Node& n = net_.nodes[static_cast<std::size_t>(k)];
      if (!active[static_cast<std::size_t>(k)]) continue;
      if (max[static_cast<std::size_t>(k)] < gen_thresh && n.model >= 0) continue;  // pruned with the models
      Token t;
      const Rel* r = nullptr;
      int count = 0;
      if (n.model < 0) {
        t = entry.tok(static_cast<std::size_t>(k));
        if (!(t.like > kLSmall)) continue;
        r = entry.rel(static_cast<std::size_t>(k));
        count = entry.count(static_cast<std::size_t>(k));
        if (n.pron) {
          t.like += static_cast<double>(penalty);
          t.like += static_cast<double>(static_cast<float>(n.pron->log_prob()) * pron_scale);
          Path p{k, frame, t.like, t.lm, t.path, t.align};
          p.alt = static_cast<std::uint32_t>(alternatives.size());
          for (int q = 1; q < count; ++q) alternatives.push_back({p.like + static_cast<double>(r[q].like), r[q].lm, r[q].path});
          p.alts = static_cast<std::uint32_t>(alternatives.size() - p.alt);
          paths.push_back(p);
          t.path = static_cast<int>(paths.size()) - 1;
          t.lm = 0;
          t.align = -1;
          if (NR > 0) {  // the word end's set: its own token alone
            out_rel[0] = {0, 0, t.path};
            r = out_rel.data();
            count = 1;
          }
        }
        if (t.like < word_thresh) continue;
        if (n.ends && t.like > gen_thresh) merge(scratch, final_set, t, r, count);
      } else {  // a tee model: its exit, or its entry straight through
        const Model& m = set_.models[static_cast<std::size_t>(n.model)];
        const std::size_t N = m.states.size() + 2;
        const std::size_t s0 = static_cast<std::size_t>(offset_[static_cast<std::size_t>(k)]);
        Token through = tok.tok(s0);
        through.like += log_a_[static_cast<std::size_t>(m.trans)][N - 1];
        merge(exit, static_cast<std::size_t>(k), through, tok.rel(s0), tok.count(s0));
        Token& e = exit.tok(static_cast<std::size_t>(k));
        if (o.models && e.like > kLSmall) record(e, k, -1, frame, e.like - scaled(e.lm));
        t = e;
        r = exit.rel(static_cast<std::size_t>(k));
        count = exit.count(static_cast<std::size_t>(k));
      }
      propagate(k, t, r, count);
    }
  };

  // HRec's CollectPaths: between frames, the records no live token leads back to are dropped
  // (a long utterance would otherwise keep every word end of every frame). The live tokens are
  // the active models' states and exits; the word ends' entries are spent by then.
  std::size_t collect_at = std::size_t{1} << 16;
  auto for_each_live = [&](auto&& fn) {
    for (int k : models) {
      const std::size_t s = static_cast<std::size_t>(offset_[static_cast<std::size_t>(k)]);
      const std::size_t n = set_.models[static_cast<std::size_t>(net_.nodes[static_cast<std::size_t>(k)].model)].states.size() + 1;
      for (std::size_t i = s; i < s + n; ++i) fn(tok.tok(i), tok.rel(i), tok.count(i));
      fn(exit.tok(static_cast<std::size_t>(k)), exit.rel(static_cast<std::size_t>(k)), exit.count(static_cast<std::size_t>(k)));
    }
  };
  auto collect = [&] {
    std::vector<char> keep(paths.size(), 0), keep_align(aligns.size(), 0);
    std::vector<int> stack;
    auto mark_aligns = [&](int a) {
      for (; a >= 0 && !keep_align[static_cast<std::size_t>(a)]; a = aligns[static_cast<std::size_t>(a)].prev)
        keep_align[static_cast<std::size_t>(a)] = 1;
    };
    for_each_live([&](Token& t, Rel* r, int n) {
      if (t.path >= 0) stack.push_back(t.path);
      for (int q = 0; q < n; ++q)
        if (r[q].path >= 0) stack.push_back(r[q].path);
      mark_aligns(t.align);
    });
    while (!stack.empty()) {
      const int p = stack.back();
      stack.pop_back();
      if (keep[static_cast<std::size_t>(p)]) continue;
      keep[static_cast<std::size_t>(p)] = 1;
      const Path& x = paths[static_cast<std::size_t>(p)];
      if (x.prev >= 0) stack.push_back(x.prev);
      for (std::size_t a = x.alt; a < x.alt + x.alts; ++a)
        if (alternatives[a].prev >= 0) stack.push_back(alternatives[a].prev);
      mark_aligns(x.align);
    }
    // the kept ones to the front, in their order, and every reference renumbered
    std::vector<int> to(paths.size(), -1), to_align(aligns.size(), -1);
    std::size_t np = 0, na = 0, nalt = 0;
    for (std::size_t a = 0; a < aligns.size(); ++a)
      if (keep_align[a]) {
        to_align[a] = static_cast<int>(na);
        aligns[na++] = aligns[a];
      }
    aligns.resize(na);
    auto align_of = [&](int a) { return a >= 0 ? to_align[static_cast<std::size_t>(a)] : -1; };
    for (AlignRecord& a : aligns) a.prev = align_of(a.prev);
    for (std::size_t p = 0; p < paths.size(); ++p)
      if (keep[p]) to[p] = static_cast<int>(np++);
    auto path_of = [&](int p) { return p >= 0 ? to[static_cast<std::size_t>(p)] : -1; };
    std::vector<Alternative> kept_alternatives;
    for (std::size_t p = 0, q = 0; p < paths.size(); ++p) {
      if (!keep[p]) continue;
      Path x = paths[p];
      const std::size_t from = x.alt;
      x.alt = static_cast<std::uint32_t>(nalt);
      for (std::size_t a = from; a < from + x.alts; ++a, ++nalt)
        kept_alternatives.push_back({alternatives[a].like, alternatives[a].lm, path_of(alternatives[a].prev)});
      x.prev = path_of(x.prev);
      x.align = align_of(x.align);
      paths[q++] = x;
    }
    paths.resize(np);
    alternatives.swap(kept_alternatives);
    for_each_live([&](Token& t, Rel* r, int n) {
      t.path = path_of(t.path);
      t.align = align_of(t.align);
      for (int q = 0; q < n; ++q) r[q].path = path_of(r[q].path);
    });
    collect_at = std::max(std::size_t{1} << 16, 2 * (paths.size() + aligns.size()));
  };

  for (int k : net_.starts) {
    Rel start{0, 0, -1};
    enter(k, Token{0.0, 0.0f, -1, -1}, &start, NR > 0 ? 1 : 0);
  }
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
      const std::size_t s = static_cast<std::size_t>(offset_[static_cast<std::size_t>(k)]);  // s + 0 HTK's state 1, s + i - 1 state i
      double best = kLZero;
      for (int j = 2; j < N; ++j) {
        const std::size_t f = static_cast<std::size_t>(j - 2);  // the new state's place in scratch
        bool any = false;
        for (int i = 1; i < N; ++i) {  // the entry and every emitting state
          const double a = la[static_cast<std::size_t>((i - 1) * N + (j - 1))];
          if (!(a > kLSmall)) continue;
          const std::size_t from = s + static_cast<std::size_t>(i - 1);
          const double v = tok.tok(from).like + a;
          if (!any) {
            scratch.copy(f, tok.tok(from), tok.rel(from), tok.count(from));
            scratch.tok(f).like = v;
            any = true;
          } else if (NR == 0) {
            if (v > scratch.tok(f).like) scratch.tok(f) = tok.tok(from), scratch.tok(f).like = v;
          } else {
            Token c = tok.tok(from);
            c.like = v;
            merge_sets(scratch, f, c, tok.rel(from), tok.count(from));
          }
        }
        Token& r = scratch.tok(f);
        if (any && r.like > gen_thresh) {
          const double outp = output(m.states[static_cast<std::size_t>(j - 2)], t, x);
          r.like += outp;
          best = std::max(best, r.like);
          if (o.states &&
              (r.align < 0 || aligns[static_cast<std::size_t>(r.align)].state != j || aligns[static_cast<std::size_t>(r.align)].node != k))
            record(r, k, j, t, r.like - outp - scaled(r.lm));
        } else {
          scratch.reset(f);
        }
      }
      tok.reset(s);
      for (int j = 2; j < N; ++j) {
        const std::size_t f = static_cast<std::size_t>(j - 2);
        tok.copy(s + static_cast<std::size_t>(j - 1), scratch.tok(f), scratch.rel(f), scratch.count(f));
      }
      max[static_cast<std::size_t>(k)] = best;
      gen_max = std::max(gen_max, best);
      bool any = false;
      for (int i = 2; i < N; ++i) {
        const double a = la[static_cast<std::size_t>((i - 1) * N + (N - 1))];
        if (!(a > kLSmall)) continue;
        const std::size_t from = s + static_cast<std::size_t>(i - 1);
        const double v = tok.tok(from).like + a;
        if (!any) {
          exit.copy(static_cast<std::size_t>(k), tok.tok(from), tok.rel(from), tok.count(from));
          exit.tok(static_cast<std::size_t>(k)).like = v;
          any = true;
        } else if (NR == 0) {
          if (v > exit.tok(static_cast<std::size_t>(k)).like)
            exit.tok(static_cast<std::size_t>(k)) = tok.tok(from), exit.tok(static_cast<std::size_t>(k)).like = v;
        } else {
          Token c = tok.tok(from);
          c.like = v;
          merge_sets(exit, static_cast<std::size_t>(k), c, tok.rel(from), tok.count(from));
        }
      }
      Token& e = exit.tok(static_cast<std::size_t>(k));
      if (!any || !(e.like > kLSmall)) exit.reset(static_cast<std::size_t>(k));
      if (o.models && !n.tee && e.like > kLSmall) record(e, k, -1, t + 1, e.like - scaled(e.lm));
      if (e.like > kLSmall) word_max = std::max(word_max, e.like + wdlk[static_cast<std::size_t>(k)]);
    }
    // word ends start the frame empty (they are made so again when they become active)
    for (int k : word_ends) active[static_cast<std::size_t>(k)] = 0;
    word_ends.clear();
    // HRec keeps its thresholds in single precision
    auto single = [](double v) { return static_cast<double>(static_cast<float>(v)); };
    word_thresh = std::max(single(word_max - word_beam), kLSmall);
    gen_thresh = std::max(single(gen_max - gen_beam), kLSmall);
    if (NR > 0) n_thresh = std::max(single(gen_max - gen_beam), kLSmall / 2);
    scratch.reset(final_set);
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
      const std::size_t k = static_cast<std::size_t>(models[q]);
      if (!net_.nodes[k].tee) propagate(static_cast<int>(k), exit.tok(k), exit.rel(k), exit.count(k));
    }
    external(t + 1);
    actives += static_cast<double>(models.size());
    if (t + 1 < T && paths.size() + aligns.size() > collect_at) collect();
  }
  const Token final_tok = scratch.tok(final_set);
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
    double like = p.like - scaled(p.lm) - static_cast<double>(penalty);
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
    // as HVite scores a word: its lattice arc's total
    const float pr = static_cast<float>(n.pron->log_prob());
    w.score = scales.total(scales.acoustic(p->like, before ? before->like : 0.0, p->lm, pr, true), p->lm, pr, true);
    w.lm = p->lm * o.lm_scale + o.penalty;
    if (p->align >= 0) w.segments = segments_of(*p, before);
    r.words.push_back(std::move(w));
    before = p;
  }
  r.lm += final_tok.lm;
  if (NR > 0)
    r.lattice = lattice_of(net_.nodes, paths, alternatives, final_tok, scratch.rel(final_set), scratch.count(final_set), T, scales);
  return r;
}

}  // namespace glossa::hmm
