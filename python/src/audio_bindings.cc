// SPDX-License-Identifier: GPL-3.0-or-later
// The speech front end: HTK's MFCC analysis (wav2feat) and forced alignment (hmmalign).
#include <limits>

#include "bindings.h"
#include "glossa/audio/mfcc.h"
#include "glossa/audio/speech_analysis.h"
#include "glossa/hmm/forced_alignment.h"
#include "glossa/hmm/mmf.h"
#include "glossa/io/htk_config.h"
#include "glossa/io/lexicon.h"

namespace glossa::python {

namespace {

// An HTK configuration: a file, a list of files (later ones win), or a dict of keys.
io::HtkConfig config_of(const py::object& config, std::string& where) {
  where = "configuration";
  if (config.is_none()) return {};
  if (py::isinstance<py::dict>(config)) {
    io::HtkConfig c;
    for (const auto& [k, v] : py::cast<py::dict>(config)) {
      std::string key = py::str(k);
      for (char& ch : key) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
      std::string value;
      if (py::isinstance<py::bool_>(v))
        value = py::cast<bool>(v) ? "T" : "F";
      else
        value = py::str(v);
      c.values[key] = value;
    }
    return c;
  }
  const std::vector<std::string> paths = paths_of(config);
  if (!paths.empty()) where = paths.back();
  return io::read_htk_configs(paths);
}

}  // namespace

void bind_audio(py::module_& m) {
  m.def(
      "wav2feat",
      [](const py::object& path, const py::object& config, int channel, bool resample) {
        std::string where;
        const audio::MfccConfig c = audio::mfcc_config(config_of(config, where), where);
        const std::string p = fspath(path);
        py::gil_scoped_release free;
        return audio::analyse_sound_file(p, c, {channel, resample});
      },
      py::arg("path"), py::kw_only(), py::arg("config") = py::none(), py::arg("channel") = 0, py::arg("resample") = false,
      "HTK's speech analysis as HCopy does it (wav2feat): a sound file -> an HtkFile of MFCCs (or FBANK; TARGETKIND, "
      "TARGETRATE, WINDOWSIZE, NUMCEPS, ... from `config`: an HTK config file, a list of them, or a dict). channel: "
      "1-based, for a file that is not mono; resample: convert a rate other than SOURCERATE's.");
  m.def(
      "mfcc",
      [](const Floats& samples, double sample_rate, const py::object& config) {
        check_shape(samples, {-1}, "samples");
        std::string where;
        const audio::MfccConfig c = audio::mfcc_config(config_of(config, where), where);
        std::vector<float> s = to_vector(samples);
        py::gil_scoped_release free;
        return audio::compute_mfcc(s, sample_rate, c, "samples");
      },
      py::arg("samples"), py::arg("sample_rate"), py::arg("config") = py::none(),
      "The same analysis of mono samples at 16-bit scale (-32768 .. 32767, as HTK reads a 16-bit file), shape (S,).");

  m.def(
      "align",
      [](const py::object& mmf, const py::object& hmmlist, const py::object& features, const py::object& transcript,
         const py::object& lexicon, const std::string& sil, const std::string& sp, bool states, bool scores, double beam, bool natural) {
        const hmm::ModelSet set = hmm::read_mmfs(paths_of(mmf));
        set.require_positive_variances("alignment");
        const hmm::ModelList list(set, hmm::read_hmm_list(fspath(hmmlist)));
        std::string source = "features";
        io::ParamFile feats;
        if (is_path(features)) {
          source = fspath(features);
          feats = io::read_param_file(source, {natural ? io::native_order() : io::ByteOrder::big});
        } else {
          feats = py::cast<io::ParamFile>(features);
        }
        hmm::check_features(feats, set, source);
        std::vector<hmm::TranscriptPhone> phones;
        if (py::isinstance<py::str>(transcript)) {
          if (lexicon.is_none()) throw py::value_error("a pinyin transcript needs lexicon= (a lexicon file)");
          const std::string lex = fspath(lexicon);
          phones = hmm::pinyin_transcript(io::pinyin_tokens(py::cast<std::string>(transcript)), io::read_lexicon(lex), sil, sp, lex);
        } else {
          for (const py::handle h : transcript) {
            const std::string name = py::isinstance<io::Label>(h) ? py::cast<io::Label>(h).name : py::cast<std::string>(h);
            phones.push_back({name, !sp.empty() && name == sp});
          }
        }
        const std::vector<hmm::AlignItem> seq = hmm::align_sequence(phones, list, source);
        py::gil_scoped_release free;
        const hmm::Alignment a = hmm::viterbi_align(set, seq, feats, beam > 0 ? beam : std::numeric_limits<double>::infinity(), source);
        return hmm::alignment_labels(a, seq, feats.sample_period, {states, scores});
      },
      py::arg("mmf"), py::arg("hmmlist"), py::arg("features"), py::arg("transcript"), py::kw_only(), py::arg("lexicon") = py::none(),
      py::arg("sil") = "sil", py::arg("sp") = "", py::arg("states") = false, py::arg("scores") = false, py::arg("beam") = 0.0,
      py::arg("natural") = false,
      "Forced alignment (hmmalign, HVite -a): the transcript's phones timed by the best Viterbi path through their "
      "HMMs. transcript: a list of phone names (or Label), or a pinyin sentence ('ni3 hao3', spelt by `lexicon`, "
      "framed by `sil`, with an optional `sp` between syllables). features: an HtkFile or a feature file. Returns a "
      "list of Label in 100 ns, one per phone, or per state with states=True ('a[2]' ...); beam 0: no pruning.");
}

}  // namespace glossa::python
