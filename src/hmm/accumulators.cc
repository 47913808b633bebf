// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/accumulators.h"

#include <algorithm>

#include <cstring>

#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"

namespace glossa::hmm {

Accumulators::Accumulators(const ModelSet& set) : dim(static_cast<std::size_t>(set.vecsize())) {
  occ.assign(set.states.size(), 0.0);
  bool single = true;
  first.push_back(0);
  at.push_back(0);
  for (const State& s : set.states) {
    single = single && s.is_single_gaussian();
    for (const Stream& st : s.streams)
      for (const Component& c : st.components) at.push_back(at.back() + static_cast<std::size_t>(c.pdf.size()));
    first.push_back(at.size() - 1);
  }
  if (!single) gaussian_occ.assign(first.back(), 0.0);
  sum.assign(at.back(), 0.0);
  sq.assign(at.back(), 0.0);
  for (const Transitions& t : set.transitions) trans.emplace_back(t.a.size(), 0.0);
  examples.assign(set.models.size(), 0.0);
}

void Accumulators::clear() {
  std::fill(occ.begin(), occ.end(), 0.0);
  std::fill(gaussian_occ.begin(), gaussian_occ.end(), 0.0);
  std::fill(sum.begin(), sum.end(), 0.0);
  std::fill(sq.begin(), sq.end(), 0.0);
  for (auto& t : trans) std::fill(t.begin(), t.end(), 0.0);
  std::fill(examples.begin(), examples.end(), 0.0);
  log_likelihood = 0;
  frames = utterances = failed = 0;
}

void Accumulators::add(const Accumulators& o) {
  if (o.occ.size() != occ.size() || o.trans.size() != trans.size() || o.examples.size() != examples.size())
    throw Error("accumulators are for different model sets");
  if (o.dim != dim) throw Error("accumulators have different vector sizes");
  if (o.at != at || o.first != first) throw Error("accumulators are for different mixtures");
  for (std::size_t i = 0; i < occ.size(); ++i) occ[i] += o.occ[i];
  for (std::size_t i = 0; i < gaussian_occ.size(); ++i) gaussian_occ[i] += o.gaussian_occ[i];
  for (std::size_t i = 0; i < sum.size(); ++i) {
    sum[i] += o.sum[i];
    sq[i] += o.sq[i];
  }
  for (std::size_t i = 0; i < trans.size(); ++i) {
    if (o.trans[i].size() != trans[i].size()) throw Error("accumulators have different transition matrices");
    for (std::size_t k = 0; k < trans[i].size(); ++k) trans[i][k] += o.trans[i][k];
  }
  for (std::size_t i = 0; i < examples.size(); ++i) examples[i] += o.examples[i];
  log_likelihood += o.log_likelihood;
  frames += o.frames;
  utterances += o.utterances;
  failed += o.failed;
}

namespace {

constexpr char kMagic[8] = {'G', 'L', 'O', 'S', 'A', 'C', 'C', '1'};
// of a set with mixtures or streams: the Gaussians' count in the header, each's occupancy and sums
constexpr char kMagicMixtures[8] = {'G', 'L', 'O', 'S', 'A', 'C', 'C', '2'};

void put(std::string& out, const void* p, std::size_t n) { out.append(static_cast<const char*>(p), n); }

class Reader {
 public:
  Reader(std::string bytes, const std::string& name) : b_(std::move(bytes)), name_(name) {}
  template <class T>
  T get() {
    T v{};
    if (pos_ + sizeof(T) > b_.size()) throw Error(name_, at_byte(static_cast<long long>(pos_)), "accumulator file ends early");
    std::memcpy(&v, b_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  void expect(std::uint64_t want, const char* what) {
    const std::size_t at = pos_;
    auto got = get<std::uint64_t>();
    if (got != want)
      throw Error(name_, at_byte(static_cast<long long>(at)),
                  std::string("accumulators are for another model set: ") + what + " " + std::to_string(got) + ", the models have " +
                      std::to_string(want));
  }
  bool done() const { return pos_ == b_.size(); }
  void skip(std::size_t n) { pos_ += n; }
  std::size_t pos() const { return pos_; }
  const std::string& bytes() const { return b_; }

 private:
  std::string b_;
  const std::string& name_;
  std::size_t pos_ = 0;
};

void append_accumulators(std::string& out, const Accumulators& acc);
Accumulators read_one(class Reader& r, const ModelSet& set);

}  // namespace

void write_accumulators(const std::string& path, const Accumulators& acc) {
  write_accumulators(path, std::vector<const Accumulators*>{&acc});
}

void write_accumulators(const std::string& path, const std::vector<const Accumulators*>& chunks) {
  std::string out;
  for (const Accumulators* a : chunks) append_accumulators(out, *a);
  write_file(path, out);
}

namespace {

void append_accumulators(std::string& out, const Accumulators& acc) {
  put(out, acc.single_gaussians() ? kMagic : kMagicMixtures, sizeof kMagic);
  auto u64 = [&](std::uint64_t v) { put(out, &v, 8); };
  auto f64 = [&](double v) { put(out, &v, 8); };
  u64(acc.states());
  u64(acc.states() == 0 ? 0 : acc.dim);
  if (!acc.single_gaussians()) {
    u64(acc.gaussian_occ.size());
    u64(acc.sum.size());
  }
  u64(acc.trans.size());
  u64(acc.examples.size());
  for (const auto& t : acc.trans) u64(t.size());
  f64(acc.log_likelihood);
  u64(static_cast<std::uint64_t>(acc.frames));
  u64(static_cast<std::uint64_t>(acc.utterances));
  u64(static_cast<std::uint64_t>(acc.failed));
  for (std::size_t s = 0; s < acc.states(); ++s) {
    f64(acc.occ[s]);
    for (std::size_t g = acc.first[s]; g < acc.first[s + 1]; ++g) {
      if (!acc.single_gaussians()) f64(acc.gaussian_occ[g]);
      for (std::size_t d = acc.at[g]; d < acc.at[g + 1]; ++d) f64(acc.sum[d]);
      for (std::size_t d = acc.at[g]; d < acc.at[g + 1]; ++d) f64(acc.sq[d]);
    }
  }
  for (const auto& t : acc.trans)
    for (double v : t) f64(v);
  for (double v : acc.examples) f64(v);
}

}  // namespace

Accumulators read_accumulators(const std::string& path, const ModelSet& set) {
  std::vector<Accumulators> chunks = read_accumulator_chunks(path, set);
  if (chunks.size() != 1)
    throw Error(path, "", "holds " + std::to_string(chunks.size()) + " chunks of accumulators; read them with read_accumulator_chunks");
  return std::move(chunks.front());
}

std::vector<Accumulators> read_accumulator_chunks(const std::string& path, const ModelSet& set) {
  Reader r(read_file(path), path);
  std::vector<Accumulators> out;
  const char* magic = Accumulators(set).single_gaussians() ? kMagic : kMagicMixtures;
  do {
    if (r.bytes().compare(r.pos(), sizeof kMagic, magic, sizeof kMagic) != 0)
      throw Error(path, at_byte(static_cast<long long>(r.pos())),
                  out.empty() ? (r.bytes().compare(0, 7, kMagic, 7) == 0 ? "accumulators of another kind of model set (mixtures or not)"
                                                                         : "not a glossa accumulator file")
                              : "expected another chunk of accumulators");
    r.skip(sizeof kMagic);
    out.push_back(read_one(r, set));
  } while (!r.done());
  return out;
}

namespace {

Accumulators read_one(Reader& r, const ModelSet& set) {
  Accumulators acc(set);
  r.expect(acc.states(), "states");
  r.expect(static_cast<std::uint64_t>(set.vecsize()), "vector size");
  if (!acc.single_gaussians()) {
    r.expect(acc.gaussian_occ.size(), "Gaussians");
    r.expect(acc.sum.size(), "Gaussian dimensions");
  }
  r.expect(acc.trans.size(), "transition matrices");
  r.expect(acc.examples.size(), "models");
  for (const auto& t : acc.trans) r.expect(t.size(), "transition matrix entries");
  acc.log_likelihood = r.get<double>();
  acc.frames = static_cast<long long>(r.get<std::uint64_t>());
  acc.utterances = static_cast<long long>(r.get<std::uint64_t>());
  acc.failed = static_cast<long long>(r.get<std::uint64_t>());
  for (std::size_t s = 0; s < acc.states(); ++s) {
    acc.occ[s] = r.get<double>();
    for (std::size_t g = acc.first[s]; g < acc.first[s + 1]; ++g) {
      if (!acc.single_gaussians()) acc.gaussian_occ[g] = r.get<double>();
      for (std::size_t d = acc.at[g]; d < acc.at[g + 1]; ++d) acc.sum[d] = r.get<double>();
      for (std::size_t d = acc.at[g]; d < acc.at[g + 1]; ++d) acc.sq[d] = r.get<double>();
    }
  }
  for (auto& t : acc.trans)
    for (double& v : t) v = r.get<double>();
  for (double& v : acc.examples) v = r.get<double>();
  return acc;
}

}  // namespace

}  // namespace glossa::hmm
