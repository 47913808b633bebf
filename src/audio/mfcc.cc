// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/audio/mfcc.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include <fftw3.h>

#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::audio {

int MfccConfig::static_dim() const {
  const bool mfcc = kind.base() == io::BaseKind::mfcc;
  return (mfcc ? num_ceps : num_chans) + (kind.has(io::qual::Zero) ? 1 : 0) + (kind.has(io::qual::E) ? 1 : 0);
}

namespace {

double number(const io::HtkConfig& c, const std::string& key, double def, double lo, double hi, const std::string& where) {
  auto v = c.get(key);
  if (!v) return def;
  auto d = parse_double(*v);
  if (!d || *d < lo || *d > hi)
    throw Error(where, key, "expected a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" + *v + "'");
  return *d;
}

bool flag(const io::HtkConfig& c, const std::string& key, bool def) { return c.get_bool(key).value_or(def); }

// HTK's mel filterbank over FFT bins (HSigP's InitFBank), 1-based bins as HTK numbers them.
struct FilterBank {
  int fft_n = 0, klo = 0, khi = 0, chans = 0;
  std::vector<int> lo_chan;   // per bin k: the channel whose upper slope bin k is on (0 = none)
  std::vector<double> lo_wt;  // weight of that lower channel
};

double mel(int k, double fres) { return 1127.0 * std::log(1.0 + (k - 1) * fres); }

FilterBank make_filterbank(int fft_n, double sample_period_100ns, int chans, double lofreq, double hifreq) {
  FilterBank fb;
  fb.fft_n = fft_n;
  fb.chans = chans;
  const double fres = 1.0e7 / (sample_period_100ns * fft_n * 700.0);
  const int nyquist_bin = fft_n / 2;
  fb.klo = 2;
  fb.khi = nyquist_bin;
  double mlo = 0, mhi = mel(nyquist_bin + 1, fres);
  if (lofreq >= 0) {
    mlo = 1127.0 * std::log(1.0 + lofreq / 700.0);
    fb.klo = std::max(2, static_cast<int>(lofreq * sample_period_100ns * 1.0e-7 * fft_n + 2.5));
  }
  if (hifreq >= 0) {
    mhi = 1127.0 * std::log(1.0 + hifreq / 700.0);
    fb.khi = std::min(nyquist_bin, static_cast<int>(hifreq * sample_period_100ns * 1.0e-7 * fft_n + 0.5));
  }
  std::vector<double> cf(chans + 2);
  for (int c = 1; c <= chans + 1; ++c) cf[c] = static_cast<double>(c) / (chans + 1) * (mhi - mlo) + mlo;
  fb.lo_chan.assign(nyquist_bin + 1, 0);
  fb.lo_wt.assign(nyquist_bin + 1, 0.0);
  for (int k = 1; k <= nyquist_bin; ++k) {
    if (k < fb.klo || k > fb.khi) {
      fb.lo_chan[k] = -1;
      continue;
    }
    const double mk = mel(k, fres);
    int c = 1;
    while (c <= chans + 1 && cf[c] < mk) ++c;
    fb.lo_chan[k] = c - 1;
  }
  for (int k = 1; k <= nyquist_bin; ++k) {
    const int c = fb.lo_chan[k];
    if (k < fb.klo || k > fb.khi)
      fb.lo_wt[k] = 0;
    else if (c > 0)
      fb.lo_wt[k] = (cf[c + 1] - mel(k, fres)) / (cf[c + 1] - cf[c]);
    else
      fb.lo_wt[k] = (cf[1] - mel(k, fres)) / (cf[1] - mlo);
  }
  return fb;
}

// HTK's regression over a sequence of vectors, edge frames repeated.
void regression(const std::vector<double>& in, std::size_t frames, int dim, int theta, std::vector<double>& out) {
  out.assign(frames * dim, 0.0);
  double denom = 0;
  for (int t = 1; t <= theta; ++t) denom += 2.0 * t * t;
  const auto last = static_cast<long>(frames) - 1;
  for (long t = 0; t <= last; ++t)
    for (int th = 1; th <= theta; ++th) {
      const long a = std::min(last, t + th), b = std::max(0L, t - th);
      for (int d = 0; d < dim; ++d) out[t * dim + d] += th * (in[a * dim + d] - in[b * dim + d]) / denom;
    }
}

}  // namespace

MfccConfig mfcc_config(const io::HtkConfig& c, const std::string& where) {
  MfccConfig m;
  if (auto k = c.get("TARGETKIND")) m.kind = io::ParamKind::parse(*k).without(io::qual::K);  // _K: how it is saved
  const io::BaseKind base = m.kind.base();
  if (base != io::BaseKind::mfcc && base != io::BaseKind::fbank)
    throw Error(where, "TARGETKIND", "only MFCC and FBANK analyses are supported, not " + m.kind.to_string());
  for (auto [q, name] : {std::pair{io::qual::N, "_N"}, {io::qual::C, "_C"}})
    if (m.kind.has(q)) throw Error(where, "TARGETKIND", std::string("qualifier ") + name + " is not supported");
  if (m.kind.has(io::qual::A) && !m.kind.has(io::qual::D)) throw Error(where, "TARGETKIND", "_A needs _D");
  m.target_rate = number(c, "TARGETRATE", m.target_rate, 1, 1e8, where);
  m.window_size = number(c, "WINDOWSIZE", m.window_size, 1, 1e8, where);
  m.preemphasis = number(c, "PREEMCOEF", m.preemphasis, 0, 1, where);
  m.hamming = flag(c, "USEHAMMING", m.hamming);
  m.num_chans = static_cast<int>(number(c, "NUMCHANS", m.num_chans, 1, 1000, where));
  m.num_ceps = static_cast<int>(number(c, "NUMCEPS", m.num_ceps, 1, 1000, where));
  if (base == io::BaseKind::mfcc && m.num_ceps >= m.num_chans) throw Error(where, "NUMCEPS", "must be below NUMCHANS");
  m.lifter = number(c, "CEPLIFTER", m.lifter, 0, 1e6, where);
  m.enormalise = flag(c, "ENORMALISE", m.enormalise);
  m.escale = number(c, "ESCALE", m.escale, 0, 1e6, where);
  m.silfloor = number(c, "SILFLOOR", m.silfloor, 0, 1e6, where);
  m.raw_energy = flag(c, "RAWENERGY", m.raw_energy);
  m.zmean_source = flag(c, "ZMEANSOURCE", m.zmean_source);
  m.lofreq = number(c, "LOFREQ", m.lofreq, -1, 1e7, where);
  m.hifreq = number(c, "HIFREQ", m.hifreq, -1, 1e7, where);
  m.use_power = flag(c, "USEPOWER", m.use_power);
  m.delta_window = static_cast<int>(number(c, "DELTAWINDOW", m.delta_window, 1, 100, where));
  m.acc_window = static_cast<int>(number(c, "ACCWINDOW", m.acc_window, 1, 100, where));
  m.dither = number(c, "ADDDITHER", m.dither, 0, 1e5, where);
  m.source_rate = number(c, "SOURCERATE", m.source_rate, 0, 1e8, where);
  return m;
}

io::ParamFile compute_mfcc(const std::vector<float>& samples, double sample_rate, const MfccConfig& m, const std::string& name) {
  const double period = 1.0e7 / sample_rate;  // 100 ns per sample
  const auto win = static_cast<std::size_t>(std::lround(m.window_size / period));
  const auto shift = static_cast<std::size_t>(std::lround(m.target_rate / period));
  if (win < 2 || shift < 1) throw Error(name, "", "WINDOWSIZE or TARGETRATE is shorter than a sample");
  if (samples.size() < win)
    throw Error(name, "", "audio is shorter than one analysis window (" + std::to_string(samples.size()) + " samples)");
  const std::size_t frames = (samples.size() - win) / shift + 1;
  int fft_n = 2;
  while (static_cast<std::size_t>(fft_n) < win) fft_n *= 2;
  const FilterBank fb = make_filterbank(fft_n, period, m.num_chans, m.lofreq, m.hifreq);
  const bool mfcc = m.kind.base() == io::BaseKind::mfcc;
  const bool want_c0 = m.kind.has(io::qual::Zero), want_e = m.kind.has(io::qual::E);
  const int sd = m.static_dim();

  std::vector<double> hamming(win, 1.0);
  if (m.hamming)
    for (std::size_t i = 0; i < win; ++i)
      hamming[i] = 0.54 - 0.46 * std::cos(2 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(win - 1));
  std::vector<double> lifter(m.num_ceps + 1, 1.0);
  if (m.lifter > 0)
    for (int i = 1; i <= m.num_ceps; ++i) lifter[i] = 1.0 + m.lifter / 2.0 * std::sin(std::numbers::pi * i / m.lifter);

  std::vector<double> buf(fft_n);
  std::vector<std::complex<double>> spec(fft_n / 2 + 1);
  fftw_plan plan = fftw_plan_dft_r2c_1d(fft_n, buf.data(), reinterpret_cast<fftw_complex*>(spec.data()), FFTW_ESTIMATE);
  std::vector<double> stat(frames * sd), fbank(m.num_chans + 1), energy(frames);
  std::uint64_t dither_state = 0x2545F4914F6CDD1DULL;  // fixed: the same file gives the same bytes
  auto dither = [&] {
    dither_state ^= dither_state << 13;
    dither_state ^= dither_state >> 7;
    dither_state ^= dither_state << 17;
    return (static_cast<double>(dither_state >> 11) * 0x1.0p-53 * 2.0 - 1.0) * m.dither;
  };
  for (std::size_t t = 0; t < frames; ++t) {
    std::fill(buf.begin(), buf.end(), 0.0);
    for (std::size_t i = 0; i < win; ++i) buf[i] = samples[t * shift + i];
    if (m.dither > 0)
      for (std::size_t i = 0; i < win; ++i) buf[i] += dither();
    if (m.zmean_source) {
      double mean = 0;
      for (std::size_t i = 0; i < win; ++i) mean += buf[i];
      mean /= static_cast<double>(win);
      for (std::size_t i = 0; i < win; ++i) buf[i] -= mean;
    }
    double e = 0;
    if (m.raw_energy)
      for (std::size_t i = 0; i < win; ++i) e += buf[i] * buf[i];
    if (m.preemphasis > 0) {
      for (std::size_t i = win - 1; i > 0; --i) buf[i] -= m.preemphasis * buf[i - 1];
      buf[0] *= 1.0 - m.preemphasis;
    }
    for (std::size_t i = 0; i < win; ++i) buf[i] *= hamming[i];
    if (!m.raw_energy)
      for (std::size_t i = 0; i < win; ++i) e += buf[i] * buf[i];
    energy[t] = e < 2.45e-308 ? -1.0e10 : std::log(e);

    fftw_execute(plan);
    std::fill(fbank.begin(), fbank.end(), 0.0);
    for (int k = fb.klo; k <= fb.khi; ++k) {
      const std::complex<double> x = spec[k - 1];  // HTK's bin k is frequency index k - 1
      const double ek = m.use_power ? std::norm(x) : std::abs(x);
      const int c = fb.lo_chan[k];
      const double t1 = fb.lo_wt[k] * ek;
      if (c > 0) fbank[c] += t1;
      if (c < m.num_chans) fbank[c + 1] += ek - t1;
    }
    for (int c = 1; c <= m.num_chans; ++c) fbank[c] = std::log(std::max(fbank[c], 1.0));

    double* out = &stat[t * sd];
    int o = 0;
    if (mfcc) {
      const double norm = std::sqrt(2.0 / m.num_chans);
      for (int j = 1; j <= m.num_ceps; ++j) {
        double s = 0;
        for (int k = 1; k <= m.num_chans; ++k) s += fbank[k] * std::cos(std::numbers::pi * j / m.num_chans * (k - 0.5));
        out[o++] = s * norm * lifter[j];
      }
      if (want_c0) {
        double s = 0;
        for (int k = 1; k <= m.num_chans; ++k) s += fbank[k];
        out[o++] = s * norm;
      }
    } else {
      for (int k = 1; k <= m.num_chans; ++k) out[o++] = fbank[k];
      if (want_c0) {
        double s = 0;
        for (int k = 1; k <= m.num_chans; ++k) s += fbank[k];
        out[o++] = s * std::sqrt(2.0 / m.num_chans);
      }
    }
    if (want_e) out[o++] = energy[t];
  }
  fftw_destroy_plan(plan);

  if (want_e && m.enormalise) {
    const double max = *std::max_element(energy.begin(), energy.end());
    const double floor = max - (m.silfloor * std::log(10.0)) / 10.0;
    for (std::size_t t = 0; t < frames; ++t) stat[t * sd + sd - 1] = 1.0 - (max - std::max(energy[t], floor)) * m.escale;
  }
  if (m.kind.has(io::qual::Z)) {  // zero mean of the cepstra (and C0), not of E
    const int nz = sd - (want_e ? 1 : 0);
    for (int d = 0; d < nz; ++d) {
      double mean = 0;
      for (std::size_t t = 0; t < frames; ++t) mean += stat[t * sd + d];
      mean /= static_cast<double>(frames);
      for (std::size_t t = 0; t < frames; ++t) stat[t * sd + d] -= mean;
    }
  }
  std::vector<double> delta, acc;
  if (m.kind.has(io::qual::D)) regression(stat, frames, sd, m.delta_window, delta);
  if (m.kind.has(io::qual::A)) regression(delta, frames, sd, m.acc_window, acc);

  io::ParamFile p;
  p.kind = m.kind;
  p.dim = m.dim();
  p.sample_period = static_cast<std::int32_t>(std::lround(m.target_rate));
  p.data.resize(frames * p.dim);
  for (std::size_t t = 0; t < frames; ++t) {
    float* f = p.frame(t);
    for (int d = 0; d < sd; ++d) {
      f[d] = static_cast<float>(stat[t * sd + d]);
      if (!delta.empty()) f[sd + d] = static_cast<float>(delta[t * sd + d]);
      if (!acc.empty()) f[2 * sd + d] = static_cast<float>(acc[t * sd + d]);
    }
  }
  return p;
}

}  // namespace glossa::audio
