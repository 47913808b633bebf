// SPDX-License-Identifier: GPL-3.0-or-later
// Dynamic features by regression windows (eq. 1-3 of the paper: X = W x).
//
// For T frames of D static values and windows w_0..w_{K-1} (w_0 usually "1 1.0"), output
// frame t is [w_0 * x, w_1 * x, ...]_t: D*K values, window k's block at offset k*D, where
// (w * x)_t = sum_j w[j] x[t + j - L] and L = (len(w)-1)/2. Frames outside 0..T-1 are the
// edge frames repeated, as HTS training and SPTK's `delta` do.
#pragma once

#include <vector>

#include "glossa/io/window.h"

namespace glossa::feat {

// x: frames x dim, row-major. Returns frames x (dim * windows.size()).
std::vector<float> apply_windows(const std::vector<float>& x, int dim, const std::vector<io::Window>& windows);
// The same sums, kept in double precision.
std::vector<double> apply_windows(const std::vector<double>& x, int dim, const std::vector<io::Window>& windows);

}  // namespace glossa::feat
