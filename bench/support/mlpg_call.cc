// SPDX-License-Identifier: GPL-3.0-or-later
// mlpg_call PDFS STATIC_DIM — the C++ side of the Python module's overhead benchmark: reads an
// SPTK pdf stream (means, variances; float32), then times gen::mlpg on it in-process (best of
// 5, no file I/O), and prints the seconds.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "glossa/gen/mlpg.h"
#include "glossa/io/raw_float.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: mlpg_call PDFS STATIC_DIM\n");
    return 2;
  }
  const int m = std::stoi(argv[2]);
  const std::vector<float> raw = glossa::io::read_raw_floats(argv[1], 2 * 3 * m);
  const glossa::gen::PdfSequence pdfs = glossa::gen::pdfs_from_stream(raw, m, 3, 0, argv[1]);
  const auto windows = glossa::io::default_windows();
  double best = 1e30;
  for (int k = 0; k < 5; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<double> c = glossa::gen::mlpg(pdfs, windows);
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (c.empty()) return 1;
  }
  std::printf("%.6f\n", best);
  return 0;
}
