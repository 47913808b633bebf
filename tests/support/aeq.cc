// SPDX-License-Identifier: GPL-3.0-or-later
// aeq — are two float32 streams equal within tolerances? (test helper, not installed)
//
// Passes when both have the same number of values and every pair satisfies
// |a - b| <= abs + rel * |b|. Prints the largest absolute difference; on failure, the first
// offending index. Exit 0 equal, 1 different, 2 usage.
//   aeq -a 1e-5 ours.f32 reference.f32
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <vector>

#include "cli/cli.h"
#include "glossa/util/atomic_file.h"

int main(int argc, char** argv) {
  double abs_tol = 1e-6, rel_tol = 0;
  std::string a_path, b_path;
  CLI::App app{"compare two float32 streams with tolerances", "aeq"};
  app.add_option("-a,--abs", abs_tol, "absolute tolerance")->capture_default_str();
  app.add_option("-r,--rel", rel_tol, "relative tolerance")->capture_default_str();
  app.add_option("A", a_path)->required();
  app.add_option("B", b_path)->required();
  return glossa::cli::run(app, argc, argv, [&] {
    auto load = [](const std::string& p) {
      std::string bytes = glossa::read_file(p);
      std::vector<float> v(bytes.size() / 4);
      std::memcpy(v.data(), bytes.data(), v.size() * 4);
      if (bytes.size() % 4) std::cerr << "aeq: " << p << ": length is not a multiple of 4 bytes\n";
      return v;
    };
    auto a = load(a_path), b = load(b_path);
    if (a.size() != b.size()) {
      std::cerr << "aeq: lengths differ: " << a.size() << " vs " << b.size() << " values\n";
      return 1;
    }
    double max_diff = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double d = std::abs(static_cast<double>(a[i]) - b[i]);
      if (!(d <= abs_tol + rel_tol * std::abs(static_cast<double>(b[i])))) {
        std::cerr << "aeq: value " << i << " differs: " << a[i] << " vs " << b[i] << " (|diff| " << d << ")\n";
        return 1;
      }
      max_diff = std::max(max_diff, d);
    }
    std::printf("%zu values, max abs diff %.3g\n", a.size(), max_diff);
    return 0;
  });
}
