// SPDX-License-Identifier: GPL-3.0-or-later
// HTS window files: the number of coefficients, then the coefficients ("3 -0.5 0.0 0.5").
//
// A window of odd length 2L+1 is centred: coefficient k (0-based) weights frame t + k - L.
// HTS's demo uses win1 "1 1.0", win2 "3 -0.5 0.0 0.5", win3 "3 1.0 -2.0 1.0": eq. 1-2.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace glossa::io {

struct Window {
  std::vector<double> coef;
  int half() const { return static_cast<int>(coef.size() / 2); }
  friend bool operator==(const Window&, const Window&) = default;
};

Window parse_window(std::string_view text, const std::string& name);
Window read_window(const std::string& path);
std::string format_window(const Window& w);
void write_window(const std::string& path, const Window& w);  // atomic

// The paper's windows (eq. 1-2): static, velocity, acceleration.
std::vector<Window> default_windows();

}  // namespace glossa::io
