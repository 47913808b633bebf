// SPDX-License-Identifier: GPL-3.0-or-later
// mlpg_call PDFS STATIC_DIM — the C++ side of the Python module's overhead benchmark: reads an
// SPTK pdf stream (means, variances; float32), then times gen::mlpg on it in-process (best of
// 5, no file I/O), and prints the seconds.
// mlpg_call --split PDFS STATIC_DIM OUT — where `mlpg`'s pdf mode spends its time, with the
// calls it makes: reading (mapping) the stream, solving (gen::mlpg_stream), writing float32 to OUT; the
// best of 5 of each, printed as "read solve write" seconds.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "glossa/gen/mlpg.h"
#include "glossa/io/raw_float.h"
#include "glossa/util/atomic_file.h"

namespace {

template <class F>
double best_of_5(const F& f) {
  double best = 1e30;
  for (int k = 0; k < 5; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const bool split = argc == 5 && std::string(argv[1]) == "--split";
  if (argc != 3 && !split) {
    std::fprintf(stderr, "usage: mlpg_call PDFS STATIC_DIM | mlpg_call --split PDFS STATIC_DIM OUT\n");
    return 2;
  }
  const std::string in = argv[split ? 2 : 1];
  const int m = std::stoi(argv[split ? 3 : 2]);
  const auto windows = glossa::io::default_windows();
  if (split) {
    std::vector<float> c;
    std::unique_ptr<glossa::io::MappedRawFloats> raw;
    const double read = best_of_5([&] {
      raw.reset();
      raw = std::make_unique<glossa::io::MappedRawFloats>(in, 2 * 3 * m);
    });
    c.resize(raw->size() / 6 / static_cast<std::size_t>(m) * static_cast<std::size_t>(m));
    const double solve = best_of_5([&] { glossa::gen::mlpg_stream(raw->data(), raw->size(), m, 3, 0, windows, c.data(), in); });
    const double write = best_of_5([&] {
      glossa::AtomicFile f(argv[4], true);
      f.write(c.data(), c.size() * sizeof(float));
      f.commit();
    });
    std::printf("%.6f %.6f %.6f\n", read, solve, write);
    return 0;
  }
  const std::vector<float> raw = glossa::io::read_raw_floats(in, 2 * 3 * m);
  const glossa::gen::PdfSequence pdfs = glossa::gen::pdfs_from_stream(raw, m, 3, 0, in);
  const double best = best_of_5([&] {
    const std::vector<double> c = glossa::gen::mlpg(pdfs, windows);
    if (c.empty()) std::exit(1);
  });
  std::printf("%.6f\n", best);
  return 0;
}
