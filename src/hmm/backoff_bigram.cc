// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/hmm/backoff_bigram.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "glossa/io/text_lines.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::hmm {
namespace {

constexpr double kLn10 = 2.30258509299404568;  // HTK's LN10
constexpr float kLogZero = -1.0e10f;           // HTK's LZERO

// HLStats' order: the start label first, the end label last, the rest by byte value.
bool before(const std::string& a, const std::string& b, const BigramOptions& o) {
  if (a == o.enter) return b != o.enter;
  if (b == o.enter) return false;
  if (a == o.exit) return false;
  if (b == o.exit) return true;
  return a < b;
}

}  // namespace

int BackoffBigram::index_of(std::string_view word) const {
  for (std::size_t i = 0; i < words.size(); ++i)
    if (words[i] == word) return static_cast<int>(i);
  return -1;
}

std::size_t BackoffBigram::bigram_count() const {
  std::size_t n = 0;
  for (const auto& v : next) n += v.size();
  return n;
}

BackoffBigram estimate_backoff_bigram(const std::vector<std::string>& vocabulary, const std::vector<io::Labels>& transcriptions,
                                      const BigramOptions& o) {
  if (o.enter == o.exit) throw Error("bigram: the start and end labels are both '" + o.enter + "'");
  BackoffBigram lm;
  lm.words = vocabulary;
  if (std::find(lm.words.begin(), lm.words.end(), o.enter) == lm.words.end()) lm.words.push_back(o.enter);
  if (std::find(lm.words.begin(), lm.words.end(), o.exit) == lm.words.end()) lm.words.push_back(o.exit);
  std::sort(lm.words.begin(), lm.words.end(), [&](const std::string& a, const std::string& b) { return before(a, b, o); });
  lm.words.erase(std::unique(lm.words.begin(), lm.words.end()), lm.words.end());
  const int V = static_cast<int>(lm.words.size());
  std::map<std::string, int> id;
  for (int i = 0; i < V; ++i) id.emplace(lm.words[static_cast<std::size_t>(i)], i);
  const int enter = id.at(o.enter), exit = id.at(o.exit);

  // counts: of each word, and of each (first, second); a label outside the vocabulary is -1,
  // and what follows it has no first word
  std::vector<long> count(static_cast<std::size_t>(V), 0);
  std::vector<std::map<int, long>> pairs(static_cast<std::size_t>(V));
  for (const io::Labels& t : transcriptions) {
    if (t.empty()) continue;
    std::size_t st = 0, en = t.size();
    if (t.front().name == o.enter) ++st;
    if (en > st && t.back().name == o.exit) --en;
    int prev = enter;
    ++count[static_cast<std::size_t>(enter)];
    for (std::size_t i = st; i < en; ++i) {
      auto it = id.find(t[i].name);
      const int w = it == id.end() ? -1 : it->second;
      if (w >= 0) ++count[static_cast<std::size_t>(w)];
      if (w == enter || w == exit) continue;                      // counted, but no bigram into them
      if (prev >= 0) ++pairs[static_cast<std::size_t>(prev)][w];  // an unknown second word (-1) counts in the total only
      prev = w;
    }
    if (prev >= 0) ++pairs[static_cast<std::size_t>(prev)][exit];
    ++count[static_cast<std::size_t>(exit)];
  }

  // unigrams, in single precision as HLStats computes them (its total is an int)
  std::vector<float> uni(static_cast<std::size_t>(V));
  int total = 0;
  for (int i = 0; i < V; ++i) {
    const float c = static_cast<float>(count[static_cast<std::size_t>(i)]);
    uni[static_cast<std::size_t>(i)] = i == enter ? 0.0f : c < o.unigram_floor ? o.unigram_floor : c;
    total = static_cast<int>(static_cast<float>(total) + uni[static_cast<std::size_t>(i)]);
  }
  for (float& u : uni) u = u / static_cast<float>(total);

  lm.next.resize(static_cast<std::size_t>(V));
  lm.backoff.assign(static_cast<std::size_t>(V), std::nullopt);
  for (int h = 0; h < V; ++h) {
    if (h == exit) continue;
    double tot = 0, kept = 0, rest = 1.0;
    for (const auto& [w, c] : pairs[static_cast<std::size_t>(h)]) {
      tot += static_cast<double>(c);
      if (w >= 0 && w != enter && c > o.threshold) {
        kept += static_cast<double>(static_cast<float>(c) - o.discount);
        rest -= uni[static_cast<std::size_t>(w)];
      }
    }
    auto& nx = lm.next[static_cast<std::size_t>(h)];
    for (const auto& [w, c] : pairs[static_cast<std::size_t>(h)])
      if (w >= 0 && w != enter && c > o.threshold)
        nx.push_back({w, static_cast<float>(std::log((static_cast<double>(c) - o.discount) / tot))});
    if (nx.empty()) continue;
    const double weight = rest > 0.0 ? (1.0 - kept / tot) / rest : 0.0;
    lm.backoff[static_cast<std::size_t>(h)] = weight > 0.0 ? static_cast<float>(std::log(weight)) : kLogZero;
  }
  for (float u : uni) lm.log_unigram.push_back(u > 0 ? static_cast<float>(std::log(u)) : kLogZero);
  return lm;
}

std::string format_arpa_bigram(const BackoffBigram& lm) {
  const float scale = static_cast<float>(1.0 / kLn10);
  auto value = [&](float log_e) {
    char buf[64];
    const float v = log_e * scale;
    if (static_cast<double>(v) < -99.999)
      std::snprintf(buf, sizeof buf, "%+6.3f", -99.999);
    else
      std::snprintf(buf, sizeof buf, "%+6.4f", static_cast<double>(v));
    return std::string(buf);
  };
  std::string out = "\\data\\\n";
  out += "ngram 1=" + std::to_string(lm.words.size()) + "\n";
  out += "ngram 2=" + std::to_string(lm.bigram_count()) + "\n";
  out += "\n\\1-grams:\n";
  for (std::size_t i = 0; i < lm.words.size(); ++i) {
    out += value(lm.log_unigram[i]) + "\t" + lm.words[i];
    // HLStats gives a back-off weight only to a word with bigrams after it
    if (lm.backoff[i] && !lm.next[i].empty()) out += "\t" + value(*lm.backoff[i]);
    out += "\n";
  }
  out += "\n\\2-grams:\n";
  for (std::size_t h = 0; h < lm.words.size(); ++h)
    for (const auto& n : lm.next[h])
      out += value(n.log_prob) + "\t" + lm.words[h] + " " + lm.words[static_cast<std::size_t>(n.word)] + "\n";
  out += "\n\\end\\\n";
  return out;
}

BackoffBigram parse_arpa_bigram(std::string_view text, const std::string& name) {
  io::TextLines lines(text, name);
  // HTK reads a value as a float and scales it to natural logs in double, kept as a float
  // (within +-100: the writer's four decimals of a single-precision value read back the same)
  auto log_e = [&](std::string_view field) {
    const auto v = parse_double(field);
    if (!v || !(std::abs(*v) <= 100))
      lines.fail("expected a log10 probability or weight (-100 to 100), found '" + std::string(field) + "'");
    return static_cast<float>(static_cast<double>(static_cast<float>(*v)) * kLn10);
  };
  if (!lines.next() || lines.line() != "\\data\\") lines.fail("expected '\\data\\' at the start of an ARPA language model");
  long counts[3] = {0, 0, 0};
  int order = 0;
  while (lines.next() && lines.line().substr(0, 6) == "ngram ") {
    const std::string_view l = lines.line().substr(6);
    const auto eq = l.find('=');
    const auto n = eq == std::string_view::npos ? std::nullopt : parse_int(trim(l.substr(0, eq)));
    const auto c = eq == std::string_view::npos ? std::nullopt : parse_int(trim(l.substr(eq + 1)));
    if (!n || !c || *c < 0 || *c > 100000000) lines.fail("expected 'ngram N=COUNT'");
    if (*n != order + 1) lines.fail("expected the count of " + std::to_string(order + 1) + "-grams");
    if (*n > 2) lines.fail("only unigrams and bigrams are read (a back-off bigram), found " + std::to_string(*n) + "-grams");
    counts[*n] = *c;
    order = static_cast<int>(*n);
  }
  if (order == 0) lines.fail("expected 'ngram 1=COUNT' after '\\data\\'");
  BackoffBigram lm;
  std::map<std::string, int, std::less<>> id;
  for (int n = 1; n <= order; ++n) {
    const std::string header = "\\" + std::to_string(n) + "-grams:";
    if (lines.line() != header) lines.fail("expected '" + header + "'");
    int last_history = -1;
    for (long k = 0; k < counts[n]; ++k) {
      if (!lines.next())
        lines.fail("the file ends inside the " + std::to_string(n) + "-grams (" + std::to_string(counts[n]) + " expected)");
      const std::size_t fields = lines.size();
      if (n == 1) {
        if (fields != 2 && fields != 3) lines.fail("expected 'log10-prob word [log10-backoff]'");
        const std::string w(lines[1]);
        if (!id.emplace(w, static_cast<int>(lm.words.size())).second) lines.fail("the word '" + w + "' is listed twice");
        lm.words.push_back(w);
        lm.log_unigram.push_back(log_e(lines[0]));
        lm.backoff.push_back(fields == 3 ? std::optional<float>(log_e(lines[2])) : std::nullopt);
        lm.next.emplace_back();
      } else {
        if (fields != 3) lines.fail("expected 'log10-prob word1 word2'");
        auto h = id.find(lines[1]), w = id.find(lines[2]);
        if (h == id.end() || w == id.end())
          lines.fail("'" + std::string(h == id.end() ? lines[1] : lines[2]) + "' is not among the 1-grams");
        if (!lm.backoff[static_cast<std::size_t>(h->second)]) lines.fail("bigram after '" + h->first + "', which has no back-off weight");
        if (h->second != last_history && !lm.next[static_cast<std::size_t>(h->second)].empty())
          lines.fail("the bigrams after '" + h->first + "' are not together");
        last_history = h->second;
        auto& nx = lm.next[static_cast<std::size_t>(h->second)];
        for (const auto& e : nx)
          if (e.word == w->second) lines.fail("the bigram '" + h->first + " " + w->first + "' is listed twice");
        nx.push_back({w->second, log_e(lines[0])});
      }
    }
    if (!lines.next()) lines.fail("expected '" + (n < order ? "\\" + std::to_string(n + 1) + "-grams:" : std::string("\\end\\")) + "'");
  }
  if (lines.line() != "\\end\\") lines.fail("expected '\\end\\'");
  for (auto& nx : lm.next) std::sort(nx.begin(), nx.end(), [](const auto& a, const auto& b) { return a.word < b.word; });
  return lm;
}

BackoffBigram read_arpa_bigram(const std::string& path) { return parse_arpa_bigram(read_file(path), path); }

}  // namespace glossa::hmm
