// SPDX-License-Identifier: GPL-3.0-or-later
// trackstats — statistics of tongue-sensor tracks, to set synthetic tracks beside real ones.
//
// Reads float32 frames (ema2feat --raw output; the first 6 values of each frame are
// T1x T1y T2x T2y T3x T3y in mm) of one or more files at one rate, and prints per channel:
// mean, sd, 5th and 95th percentile, and the 90 % power bandwidth (Hz below which 90 % of the
// mean-removed power lies, FFTW); per sensor: median and 95th percentile speed (mm/s, central
// differences of the 2-D position). Test and documentation helper, not installed.
//
//   trackstats -r 200 -d 18 a.f32 b.f32 ...
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <fftw3.h>

#include "cli/cli.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"

namespace {

using namespace glossa;

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(static_cast<double>(v.size()) - 1, p * static_cast<double>(v.size())))];
}

}  // namespace

int main(int argc, char** argv) {
  double rate = 200;
  int dim = 6;
  std::vector<std::string> files;
  std::string label = "-";
  CLI::App app{"Statistics of tongue-sensor tracks (float32 frames).", "trackstats"};
  app.add_option("FILES", files, "float32 track files")->required();
  app.add_option("-r,--rate", rate, "frame rate in Hz")->capture_default_str();
  app.add_option("-d,--dim", dim, "values per frame (first 6 are used)")->capture_default_str()->check(CLI::Range(6, 1000));
  app.add_option("-l,--label", label, "first column of every row")->capture_default_str();
  return cli::run(app, argc, argv, [&] {
    const char* names[6] = {"T1x", "T1y", "T2x", "T2y", "T3x", "T3y"};
    std::vector<double> values[6], speeds[3], power_total(6, 0.0);
    // Power spectra summed over files on a common 0.25 Hz grid up to Nyquist.
    const double df = 0.25;
    std::vector<std::vector<double>> spectrum(6, std::vector<double>(static_cast<std::size_t>(rate / 2 / df) + 2, 0.0));
    for (const std::string& f : files) {
      std::string bytes = read_file(f);
      if (bytes.size() % (sizeof(float) * dim) != 0) throw Error(f, "", "size is not a whole number of frames");
      const std::size_t n = bytes.size() / sizeof(float) / dim;
      if (n < 8) throw Error(f, "", "fewer than 8 frames");
      std::vector<float> x(n * dim);
      std::copy_n(bytes.data(), bytes.size(), reinterpret_cast<char*>(x.data()));
      for (int c = 0; c < 6; ++c) {
        std::vector<double> ch(n);
        double mean = 0;
        for (std::size_t i = 0; i < n; ++i) mean += ch[i] = x[i * dim + c];
        mean /= static_cast<double>(n);
        values[c].insert(values[c].end(), ch.begin(), ch.end());
        std::vector<double> in(n);
        for (std::size_t i = 0; i < n; ++i) in[i] = ch[i] - mean;
        std::vector<fftw_complex> out(n / 2 + 1);
        fftw_plan p = fftw_plan_dft_r2c_1d(static_cast<int>(n), in.data(), out.data(), FFTW_ESTIMATE);
        fftw_execute(p);
        fftw_destroy_plan(p);
        for (std::size_t k = 1; k < out.size(); ++k) {
          double pw = out[k][0] * out[k][0] + out[k][1] * out[k][1];
          double hz = static_cast<double>(k) * rate / static_cast<double>(n);
          spectrum[c][std::min(spectrum[c].size() - 1, static_cast<std::size_t>(hz / df))] += pw;
          power_total[c] += pw;
        }
      }
      for (int s = 0; s < 3; ++s)
        for (std::size_t i = 1; i + 1 < n; ++i) {
          double vx = (x[(i + 1) * dim + 2 * s] - x[(i - 1) * dim + 2 * s]) * rate / 2;
          double vy = (x[(i + 1) * dim + 2 * s + 1] - x[(i - 1) * dim + 2 * s + 1]) * rate / 2;
          speeds[s].push_back(std::hypot(vx, vy));
        }
    }
    std::printf("label\tchannel\tmean\tsd\tp5\tp95\tband90_hz\tspeed50\tspeed95\n");
    for (int c = 0; c < 6; ++c) {
      double m = 0, q = 0;
      for (double v : values[c]) m += v;
      m /= static_cast<double>(values[c].size());
      for (double v : values[c]) q += (v - m) * (v - m);
      double sd = std::sqrt(q / static_cast<double>(values[c].size()));
      double acc = 0, band = 0;
      for (std::size_t k = 0; k < spectrum[c].size(); ++k) {
        acc += spectrum[c][k];
        if (acc >= 0.9 * power_total[c]) {
          band = (static_cast<double>(k) + 1) * df;
          break;
        }
      }
      const int s = c / 2;
      std::printf("%s\t%s\t%.1f\t%.2f\t%.1f\t%.1f\t%.2f\t%.0f\t%.0f\n", label.c_str(), names[c], m, sd, percentile(values[c], 0.05),
                  percentile(values[c], 0.95), band, c % 2 ? NAN : percentile(speeds[s], 0.5), c % 2 ? NAN : percentile(speeds[s], 0.95));
    }
    return 0;
  });
}
