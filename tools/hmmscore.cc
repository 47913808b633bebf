// SPDX-License-Identifier: GPL-3.0-or-later
// hmmscore — recognition results scored against reference transcriptions (HTK's HResults).
//
// In:  LIST, the labels that may occur (HResults' label list; -p needs every label in it), and
//      the recognised transcriptions: MLFs (each entry is one file) or label files. A
//      recognised file "dir/utt.rec" is scored against "dir/utt.lab" (-L replaces the folder,
//      -X the extension), found in the MLFs given with -I (HTK's matching: "*/utt.lab" by file
//      name, a pattern with wildcards against the whole path) or else on disk.
// Out: HResults' report on stdout, line for line: the sentence and word counts (%Correct;
//      %Corr = H/N, Acc = (H-I)/N), per file with -f, the aligned transcriptions of the files
//      with errors with -t, the confusion matrix with -p, per speaker with -k, in NIST's tables
//      with -h. The alignment is HResults' (see
//      glossa/hmm/transcription_alignment.h), so the counts are the same.
//
// Example:
//   hmmscore -I mono.mlf monolist rec.mlf
//   hmmscore -e '???' sil -p -I mono.mlf monolist rec.mlf
#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <optional>

#include "cli/cli.h"
#include "glossa/hmm/model_set.h"
#include "glossa/hmm/transcription_alignment.h"
#include "glossa/io/mlf.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"
#include "glossa/util/glob.h"

namespace {

using namespace glossa;

struct Options {
  std::string list;
  std::vector<std::string> recognised, mlfs;
  std::vector<std::pair<std::string, std::string>> equivalences;  // (class, label)
  std::string phrase = "SENT", unit = "WORD", null_class = "???", label_dir, label_ext = "lab", speaker_mask;
  int depth = 1, max_files = 0, max_word_len = 5;
  bool ignore_case = false, full = false, nist = false, nist_format = false, confusion = false, strip = false, aligned = false,
       echo = false;
};

// printf into a string (the report's numbers are C's "%6.2f" and friends, and so its digits)
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* fmt, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, fmt);
  const int n = std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  if (n < static_cast<int>(sizeof buf)) return std::string(buf, static_cast<std::size_t>(n));
  std::string big(static_cast<std::size_t>(n) + 1, '\0');
  va_start(ap, fmt);
  std::vsnprintf(big.data(), big.size(), fmt, ap);
  va_end(ap);
  big.pop_back();
  return big;
}

// HResults' banner: width+1 characters, the title centred in spaces.
std::string bar(char c, const std::string& title, int width = 66) {
  const int tlen = title.empty() ? 0 : static_cast<int>(title.size()) + 2, k = (width - tlen) / 2;
  std::string s(static_cast<std::size_t>(k), c);
  if (tlen > 0) s += " " + title + " ";
  s += std::string(static_cast<std::size_t>(width - k - tlen + 1), c);
  return s + "\n";
}

// A name longer than max shows its last max characters, the first of them replaced by '>'.
std::string clip(const std::string& s, std::size_t max) {
  if (s.size() <= max) return s;
  std::string t = s.substr(s.size() - max);
  t[0] = '>';
  return t;
}

// HResults' NIST table rule: the 4-space margin, then left, width times c, right.
std::string nist_bar(int width, char c, char left, char right, bool margin = true) {
  return (margin ? "    " : "") + std::string(1, left) + std::string(static_cast<std::size_t>(width), c) + std::string(1, right) + "\n";
}

// HResults' speaker mask (-k): the whole name matches, '*' any run of characters, '?' any one,
// '%' any one that becomes the next character of the speaker's name; tried in HResults' order,
// so the name is the one HResults finds. A place (name offset, mask offset) that failed once
// fails again whatever was captured before it, so it is not tried twice: HResults' search is
// exponential in the stars, this one quadratic.
struct MaskMatch {
  const std::string& name;
  const std::string& mask;
  std::string speaker;
  std::vector<char> failed;  // (name offset) x (mask offset + 1)
  bool at(std::size_t i, std::size_t j, int minplen, int stars) {
    const int slen = static_cast<int>(name.size() - i);
    if (slen == 0 && minplen == 0) return true;
    if ((stars == 0 && minplen != slen) || minplen > slen) return false;
    char& f = failed[i * (mask.size() + 1) + j];
    if (f) return false;
    bool match = false;
    if (mask[j] == '*') {
      match = at(i + 1, j, minplen, stars) || at(i, j + 1, minplen, stars - 1) || at(i + 1, j + 1, minplen, stars - 1);
    } else if (mask[j] == '%') {
      const std::size_t len = speaker.size();
      speaker += name[i];
      match = at(i + 1, j + 1, minplen - 1, stars);
      if (!match) speaker.resize(len);
    } else if (mask[j] == name[i] || mask[j] == '?') {
      match = at(i + 1, j + 1, minplen - 1, stars);
    }
    if (!match) f = 1;
    return match;
  }
};
std::optional<std::string> speaker_of(const std::string& mask, const std::string& name) {
  int minplen = 0, stars = 0;
  for (char c : mask) (c == '*' ? stars : minplen) += 1;
  MaskMatch m{name, mask, {}, std::vector<char>((name.size() + 1) * (mask.size() + 1), 0)};
  if (!m.at(0, 0, minplen, stars)) return std::nullopt;
  return m.speaker;
}

std::string name_of(const std::string& fn) {
  const auto slash = fn.rfind('/');
  return slash == std::string::npos ? fn : fn.substr(slash + 1);
}

// HTK's MakeFN: fn with its folder replaced by dir (if given) and its extension by ext.
std::string make_fn(const std::string& fn, const std::string& dir, const std::string& ext) {
  const std::string base_ext = name_of(fn), path = fn.substr(0, fn.size() - base_ext.size());
  const auto dot = base_ext.rfind('.');
  const std::string base = dot == std::string::npos ? base_ext : base_ext.substr(0, dot);
  std::string out = dir.empty() ? path : dir;
  if (!out.empty() && out.back() != '/') out += '/';
  out += base;
  if (!ext.empty()) out += "." + ext;
  return out;
}

// HTK's MLF patterns: "*/name" (no other wildcard) names a file in any folder, a pattern with
// no wildcard one path, any other a whole path by wildcards.
bool any_path(const std::string& p) {
  return p.find('?') == std::string::npos && p.size() > 2 && p[0] == '*' && p[1] == '/' && p.find('*', 2) == std::string::npos;
}
bool htk_mlf_matches(const std::string& pattern, const std::string& fname) {
  if (any_path(pattern)) return pattern.compare(2, std::string::npos, name_of(fname)) == 0;
  if (pattern.find('?') == std::string::npos && pattern.find('*') == std::string::npos) return pattern == fname;
  return glob_match(pattern, fname);
}
// The name HTK gives an MLF entry's file: its pattern, without a leading "*/".
std::string entry_name(const std::string& pattern) { return any_path(pattern) ? pattern.substr(2) : pattern; }

// The counts of a run of files (all, or a speaker's), and HResults' percentages of them, each
// computed in single precision as HResults computes it.
struct Tally {
  long hit = 0, del = 0, sub = 0, ins = 0, labels = 0, sentences = 0, right = 0;
  void add(const hmm::AlignmentCounts& c) {
    del += c.deletions, ins += c.insertions, sub += c.substitutions, hit += c.hits;
    labels += c.reference_labels();
    ++sentences;
    if (c.errors() == 0) ++right;
  }
  float accuracy() const { return static_cast<float>(100.0 * static_cast<float>(hit - ins) / static_cast<float>(labels)); }
  float correct() const { return static_cast<float>(100.0 * static_cast<float>(hit) / static_cast<float>(labels)); }
  float sentences_correct() const { return static_cast<float>(100.0 * (static_cast<float>(right) / static_cast<float>(sentences))); }
};

// NIST's Sub Del Ins Err columns: each count in % of the n reference labels, then 100 - accuracy.
std::string nist_errors(long sub, long del, long ins, long n, float accuracy) {
  auto share = [&](long k) { return static_cast<float>(100.0 * static_cast<float>(k) / static_cast<float>(n)); };
  return format("%7.2f%7.2f%7.2f%7.2f", share(sub), share(del), share(ins), static_cast<float>(100.0 - accuracy));
}

class Scorer {
 public:
  explicit Scorer(const Options& o) : o_(o) {
    for (const auto& e : hmm::read_hmm_list(o.list)) {
      index_.emplace(e.logical, static_cast<int>(names_.size()));
      names_.push_back(e.logical);
    }
    // the classes, each applied in turn, the last given first (as HResults keeps them)
    classes_.assign(o.equivalences.rbegin(), o.equivalences.rend());
    if (o.confusion) {
      matrix_.assign(names_.size() * names_.size(), 0);
      deleted_.assign(names_.size(), 0);
      inserted_.assign(names_.size(), 0);
    }
    if (o.full && !o.nist_format) out_ += bar('-', "Sentence Scores", width_);
    if (!o.nist_format && !o.speaker_mask.empty()) width_ += 11;  // room for the speakers' lines
  }

  void add_reference_mlf(const std::string& path) {
    mlfs_.push_back(io::read_mlf(path));
    ref_id_ = path;
  }
  // A recognised MLF, entry by entry (its entries are also where references are looked for, as
  // HTK's MLFs are one table); false once -m files are done.
  bool score_mlf(const std::string& path, const std::string& text) {
    mlfs_.push_back(io::parse_mlf(text, path));
    const io::Mlf& m = mlfs_.back();
    for (const io::MlfEntry& e : m.entries) {
      std::vector<io::Labels> alternatives{e.labels};
      alternatives.insert(alternatives.end(), e.alternatives.begin(), e.alternatives.end());
      if (!score_file(entry_name(e.pattern), alternatives)) return false;
    }
    return true;
  }
  bool score_label_file(const std::string& path, const std::string& text) {
    return score_file(path, io::parse_htk_label_alternatives(text, path));
  }
  void name_recognised(const std::string& arg) {
    if (rec_ids_.size() < 5) rec_ids_.push_back(arg);
  }
  std::string report() {
    if (files_ >= o_.max_files && o_.max_files > 0) out_ += format("\n** HResults terminated after %d files **\n\n", files_);
    if (files_ == 0) return out_ + "No transcriptions found\n";
    header();
    const Tally& a = total_;
    const float accuracy = a.accuracy(), correct = a.correct(), sentences = a.sentences_correct();
    const bool speakers = !o_.speaker_mask.empty();
    if (o_.nist_format) {
      if (!speakers) {
        out_ += nist_bar(61, '=', '|', '|');
        out_ += "    |           # Snt |  Corr    Sub    Del    Ins    Err  S. Err |\n";
        out_ += nist_bar(61, '-', '|', '|');
      } else {
        speaker_results();
        out_ += nist_bar(61, '=', '|', '|');
      }
      out_ += "    | Sum/Avg |";
      out_ += format("%5ld  |%7.2f", a.sentences, correct) + nist_errors(a.sub, a.del, a.ins, a.labels, accuracy) +
              format("%7.2f |\n", 100.0 - sentences);
      out_ += nist_bar(61, '-', '`', '\'');
      if (o_.confusion) confusion_matrix();
    } else {
      if (speakers) speaker_results();
      out_ += bar('-', "Overall Results", width_);
      out_ +=
          format("%s: %%Correct=%.2f [H=%ld, S=%ld, N=%ld]\n", o_.phrase.c_str(), sentences, a.right, a.sentences - a.right, a.sentences);
      out_ += format("%s: %%Corr=%.2f, Acc=%.2f", o_.unit.c_str(), correct, accuracy);
      out_ += format(" [H=%ld, D=%ld, S=%ld, I=%ld, N=%ld]\n", a.hit, a.del, a.sub, a.ins, a.labels);
      if (o_.confusion) confusion_matrix();
      out_ += bar('=', "", width_);
    }
    if (speaker_fails_ > 0) out_ += format("\n** Speaker Pattern '%s' Failed %d Times **\n\n", o_.speaker_mask.c_str(), speaker_fails_);
    return out_;
  }

 private:
  std::vector<std::string> normalised(const io::Labels& labels) const {
    std::vector<std::string> v;
    for (const io::Label& l : labels) v.push_back(o_.strip ? io::tri_strip(l.name) : l.name);
    for (const auto& [cls, eq] : classes_)
      for (auto& n : v)
        if (n == eq) n = cls;
    if (o_.ignore_case)
      for (auto& n : v)
        for (char& c : n) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return v;
  }

  const io::Labels* find_reference(const std::string& lab, io::Labels& from_disk) const {
    for (const io::Mlf& m : mlfs_)
      for (const io::MlfEntry& e : m.entries)
        if (htk_mlf_matches(e.pattern, lab)) return &e.labels;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(lab, ec)) return nullptr;
    from_disk = io::read_htk_labels(lab);
    return &from_disk;
  }

  bool score_file(const std::string& rec, const std::vector<io::Labels>& alternatives) {
    if (o_.max_files > 0 && files_ >= o_.max_files) return false;
    ++files_;
    const std::string lab = make_fn(rec, o_.label_dir, o_.label_ext);
    io::Labels disk;
    const io::Labels* ref_labels = find_reference(lab, disk);
    if (!ref_labels) throw Error(rec, "", "no reference transcription " + lab + " (in the -I MLFs or on disk)");
    if (ref_labels->empty()) {
      cli::warn("hmmscore", "reference transcription " + lab + " of " + rec + " is empty; not scored");
      return true;
    }
    const std::vector<std::string> ref = normalised(*ref_labels);
    std::optional<hmm::TranscriptionAlignment> best;
    std::vector<std::string> best_test;
    const std::size_t n = std::min(alternatives.size(), static_cast<std::size_t>(o_.depth));
    for (std::size_t i = 0; i < n; ++i) {
      if (alternatives[i].empty()) {
        cli::warn("hmmscore", "recognised transcription " + rec + "(" + std::to_string(i + 1) + ") is empty");
        break;
      }
      std::vector<std::string> test = normalised(alternatives[i]);
      auto a = hmm::align_transcriptions(ref, test, o_.null_class, o_.nist ? hmm::AlignmentRule::nist : hmm::AlignmentRule::htk);
      if (!best || a.counts.errors() < best->counts.errors()) best = std::move(a), best_test = std::move(test);
    }
    if (!best) return true;
    const hmm::AlignmentCounts& c = best->counts;
    total_.add(c);
    const bool error = c.errors() > 0;
    if (!o_.speaker_mask.empty()) {
      if (const auto name = speaker_of(o_.speaker_mask, rec)) {
        auto it = std::find_if(speakers_.begin(), speakers_.end(), [&](const Speaker& k) { return k.name >= *name; });
        if (it == speakers_.end() || it->name != *name) it = speakers_.insert(it, Speaker{*name, {}});
        it->counts.add(c);
      } else {
        ++speaker_fails_;
      }
    }
    if (o_.full) {
      if (!header_done_) {
        header();
        if (!o_.nist_format) out_ += bar('-', "File Results", width_);
      }
      const int nc = c.reference_labels();
      const float accuracy = static_cast<float>(100.0 * (static_cast<float>(c.hits - c.insertions) / static_cast<float>(nc)));
      const float correct = static_cast<float>(100.0 * (static_cast<float>(c.hits) / static_cast<float>(nc)));
      if (o_.nist_format) {
        out_ += nist_bar(61, '-', '|', '|');
        out_ += format("    | %15s |%7.2f", clip(name_of(rec), 15).c_str(), correct) +
                nist_errors(c.substitutions, c.deletions, c.insertions, nc, accuracy) + "        |\n";
      } else {
        out_ += format("%s:  %6.2f(%6.2f)  [H=%4d, D=%3d, S=%3d, I=%3d, N=%3d]\n", name_of(rec).c_str(), correct, accuracy, c.hits,
                       c.deletions, c.substitutions, c.insertions, nc);
      }
    }
    if (o_.aligned && error) aligned_transcription(lab, rec, ref, best_test, best->path);
    if (o_.confusion) count_confusions(rec, ref, best_test, best->path);
    return true;
  }

  void aligned_transcription(const std::string& lab, const std::string& rec, const std::vector<std::string>& ref,
                             const std::vector<std::string>& test, const std::vector<hmm::AlignedPair>& path) {
    std::string ref_line = " LAB: ", test_line = " REC: ";
    for (const auto& p : path) {
      const std::string r = p.ref >= 0 ? ref[static_cast<std::size_t>(p.ref)] : "";
      const std::string t = p.test >= 0 ? test[static_cast<std::size_t>(p.test)] : "";
      if ((p.ref >= 0 && r == o_.null_class) || (p.test >= 0 && t == o_.null_class)) continue;
      const std::size_t width = std::max(r.size(), t.size()) + 1;
      ref_line += r + std::string(width - r.size(), ' ');
      test_line += t + std::string(width - t.size(), ' ');
    }
    out_ += "Aligned transcription: " + lab + " vs " + rec + "\n" + ref_line + "\n" + test_line + "\n";
  }

  int index_of(const std::string& label, const std::string& rec) const {
    auto it = index_.find(label);
    if (it == index_.end()) throw Error(rec, "", "label '" + label + "' is not in the label list " + o_.list + " (-p counts by it)");
    return it->second;
  }

  void count_confusions(const std::string& rec, const std::vector<std::string>& ref, const std::vector<std::string>& test,
                        const std::vector<hmm::AlignedPair>& path) {
    const std::size_t L = names_.size();
    for (const auto& p : path) {
      const bool r_null = p.ref >= 0 && ref[static_cast<std::size_t>(p.ref)] == o_.null_class;
      const bool t_null = p.test >= 0 && test[static_cast<std::size_t>(p.test)] == o_.null_class;
      if (p.ref >= 0 && p.test >= 0) {
        if (r_null || t_null) continue;
        ++matrix_[static_cast<std::size_t>(index_of(ref[static_cast<std::size_t>(p.ref)], rec)) * L +
                  static_cast<std::size_t>(index_of(test[static_cast<std::size_t>(p.test)], rec))];
      } else if (p.ref >= 0) {
        if (!r_null) ++deleted_[static_cast<std::size_t>(index_of(ref[static_cast<std::size_t>(p.ref)], rec))];
      } else if (!t_null) {
        ++inserted_[static_cast<std::size_t>(index_of(test[static_cast<std::size_t>(p.test)], rec))];
      }
    }
  }

  // Rows: the reference labels that occur; columns: the recognised ones; then the deletions and
  // each row's %correct / its errors as a share of all reference labels; last, the insertions.
  void confusion_matrix() {
    const std::size_t L = names_.size();
    auto m = [&](std::size_t i, std::size_t j) { return matrix_[i * L + j]; };
    std::size_t maxlen = 0;
    for (const auto& n : names_) maxlen = std::max(maxlen, n.size());
    maxlen = std::min(maxlen, static_cast<std::size_t>(o_.max_word_len));
    out_ += bar('-', "Confusion Matrix", width_);
    std::vector<bool> seen(L);
    for (std::size_t j = 0; j < L; ++j) {
      long k = inserted_[j];
      for (std::size_t i = 0; i < L; ++i) k += m(i, j);
      seen[j] = k != 0;
    }
    for (std::size_t row = 0; row < maxlen; ++row) {
      out_ += "     ";
      for (std::size_t i = 0; i < L; ++i)
        if (seen[i]) out_ += format("  %c ", row < names_[i].size() ? names_[i][row] : ' ');
      if (row + 1 == maxlen) out_ += " Del [ %c / %e]";
      out_ += "\n";
    }
    for (std::size_t i = 0; i < L; ++i) {
      long k = deleted_[i];
      for (std::size_t j = 0; j < L; ++j) k += m(i, j);
      if (k == 0) continue;
      out_ += format("%4s ", names_[i].substr(0, 4).c_str());
      long row_errors = 0;
      for (std::size_t j = 0; j < L; ++j) {
        if (!seen[j]) continue;
        const long e = m(i, j);
        if (i != j) row_errors += e;
        out_ += e < 100 ? format(" %2ld ", e) : format("%4ld", e);
      }
      out_ += format("%4ld", deleted_[i]);
      if (row_errors > 0) {
        const float correct = static_cast<float>(100.0 * static_cast<float>(m(i, i)) / static_cast<float>(m(i, i) + row_errors));
        const float share = static_cast<float>(100.0 * static_cast<float>(row_errors) / static_cast<float>(total_.labels));
        out_ += format(" [%4.1f/%3.1f]\n", correct, share);
      } else {
        out_ += "\n";
      }
    }
    out_ += "Ins ";
    for (std::size_t j = 0; j < L; ++j)
      if (seen[j]) out_ += format("%4ld", inserted_[j]);
    out_ += "\n";
  }

  // the speakers in name order (-k), as HResults' PrintSpkrStats
  void speaker_results() {
    header();
    if (o_.nist_format) {
      out_ += nist_bar(61, '-', '|', '|');
      out_ += "    |    SPKR | # Snt |  Corr    Sub    Del    Ins    Err  S. Err |\n";
    } else {
      out_ += bar('-', "Speaker Results", width_);
      out_ += "spkr: %Corr( %Acc )  [ Hits, Dels, Subs, Ins, #Words] %S.Corr [ #Sent ]\n";
      out_ += bar('-', "", width_);
    }
    for (const Speaker& k : speakers_) {
      const Tally& t = k.counts;
      const float accuracy = t.accuracy(), correct = t.correct(), sentences = t.sentences_correct();
      if (o_.nist_format) {
        out_ += nist_bar(61, '-', '|', '|');
        out_ += format("    | %7s |", clip(k.name, 7).c_str());
        out_ += format("%5ld  |%7.2f", t.sentences, correct) + nist_errors(t.sub, t.del, t.ins, t.labels, accuracy) +
                format("%7.2f |\n", 100.0 - sentences);
      } else {
        out_ += format("%s: %6.2f(%6.2f)  [H=%4ld, D=%3ld, S=%3ld, I=%3ld, N=%4ld]", clip(k.name, 8).c_str(), correct, accuracy, t.hit,
                       t.del, t.sub, t.ins, t.labels);
        out_ += format(" %6.2f [N=%3ld]\n", sentences, t.sentences);
      }
    }
  }

  void header() {
    if (header_done_) return;
    header_done_ = true;
    const std::time_t now = std::time(nullptr);
    std::string date = std::ctime(&now);
    if (!date.empty() && date.back() == '\n') date.pop_back();
    if (o_.nist_format) {
      auto padded = [](const std::string& text, int width) {  // the text, then spaces to the table's edge
        return text + nist_bar(std::max(0, width), ' ', ' ', '|', false);
      };
      out_ += nist_bar(61, '-', ',', '.');
      out_ += padded("    | HTK Results Analysis at " + date, 35 - static_cast<int>(date.size()));
      const std::string ref = clip(ref_id_.empty() ? o_.label_dir : ref_id_, 54);
      out_ += padded("    | Ref: " + ref, 54 - static_cast<int>(ref.size()));
      for (std::size_t i = 0; i < rec_ids_.size(); ++i) {
        const std::string rec = clip(rec_ids_[i], 54);
        out_ += padded((i == 0 ? "    | Rec: " : "    |    : ") + rec, 54 - static_cast<int>(rec.size()));
      }
      if (o_.full) {
        out_ += nist_bar(61, '-', '|', '|');
        out_ += "    |      FILE       |  Corr    Sub    Del    Ins    Err         |\n";
      }
      return;
    }
    out_ += bar('=', "HTK Results Analysis", width_);
    out_ += "  Date: " + date + "\n";
    out_ += "  Ref : " + clip(ref_id_.empty() ? o_.label_dir : ref_id_, 70) + "\n";
    for (std::size_t i = 0; i < rec_ids_.size(); ++i) out_ += (i == 0 ? "  Rec : " : "      : ") + clip(rec_ids_[i], 70) + "\n";
  }

  const Options& o_;
  std::vector<std::string> names_;
  std::map<std::string, int> index_;
  std::vector<std::pair<std::string, std::string>> classes_;
  std::vector<io::Mlf> mlfs_;
  std::string ref_id_, out_;
  std::vector<std::string> rec_ids_;
  bool header_done_ = false;
  int files_ = 0, width_ = 66;  // width_: HResults' banners, wider with speakers
  struct Speaker {
    std::string name;
    Tally counts;
  };
  std::vector<Speaker> speakers_;  // in name order
  int speaker_fails_ = 0;
  Tally total_;
  std::vector<long> matrix_, deleted_, inserted_;
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "Recognition results against reference transcriptions (HTK's HResults).\n"
      "Usage: hmmscore [-e CLASS LABEL]... [-f] [-p] [-t] [-d N] -I REF.mlf LIST REC.mlf|REC.rec...",
      "hmmscore"};
  app.set_help_flag("--help", "Print this help message and exit");  // -h is HResults' NIST layout
  app.add_option("LIST", o.list, "the labels that may occur (one per line)")->required()->type_name("LIST");
  app.add_option("REC", o.recognised, "recognised transcriptions: MLFs or label files")->type_name("FILE");
  app.add_option("-I", o.mlfs, "reference MLF, repeatable")->type_name("MLF")->allow_extra_args(false);
  app.add_option("-e", o.equivalences, "count LABEL as CLASS (CLASS ??? : ignore LABEL), repeatable")
      ->type_name("CLASS LABEL")
      ->allow_extra_args(false);
  app.add_option("-a", o.phrase, "name of the sentence-level line")->capture_default_str();
  app.add_option("-b", o.unit, "name of the label-level line")->capture_default_str();
  app.add_flag("-c", o.ignore_case, "ignore case (labels are upper-cased)");
  app.add_option("-d", o.depth, "score the best of the first N alternatives (///)")->capture_default_str()->check(CLI::Range(1, 1 << 30));
  app.add_flag("-f", o.full, "results per file");
  app.add_flag("-h", o.nist_format, "NIST's layout: the results in tables");
  app.add_option("-k", o.speaker_mask, "results per speaker too, the name from each file's by MASK (% a character of it, * ? any)")
      ->type_name("MASK")
      ->check([](const std::string& m) {
        return m.find('%') == std::string::npos ? std::string("the mask has no % for the speaker's name") : std::string();
      });
  app.add_option("-m", o.max_files, "score only the first N recognised files")->check(CLI::Range(1, 1 << 30));
  app.add_flag("-n", o.nist, "NIST's alignment costs (4, 3, 3)");
  app.add_flag("-p", o.confusion, "confusion matrix");
  app.add_flag("-s", o.strip, "strip triphone contexts (a-b+c is b)");
  app.add_flag("-t", o.aligned, "the aligned transcriptions of the files with errors");
  app.add_option("-z", o.null_class, "the null class: its labels are not scored")->capture_default_str();
  app.add_option("-L", o.label_dir, "folder of the reference label files")->type_name("DIR");
  app.add_option("-X", o.label_ext, "extension of the reference label files")->capture_default_str();
  app.add_option("--max-word-length", o.max_word_len, "characters of a label shown in the matrix's heading (MAXWORDLEN)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  app.add_flag("-A", o.echo, "echo the command line to stderr");
  return cli::run(app, argc, argv, [&] {
    if (o.echo) cli::echo_command_line(argc, argv);
    Scorer s(o);
    for (const auto& m : o.mlfs) s.add_reference_mlf(m);
    for (const auto& r : o.recognised) {
      s.name_recognised(r);
      const std::string text = read_file(r);
      const bool more = io::is_mlf_text(text) ? s.score_mlf(r, text) : s.score_label_file(r, text);
      if (!more) break;
    }
    const std::string report = s.report();
    std::fwrite(report.data(), 1, report.size(), stdout);
    return 0;
  });
}
