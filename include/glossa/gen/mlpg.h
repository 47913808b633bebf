// SPDX-License-Identifier: GPL-3.0-or-later
// Maximum-likelihood parameter generation (eq. 4 of the paper; Tokuda et al. 2000).
//
// Given per frame t a Gaussian over the observation o_t = [w_0 * c, w_1 * c, ...]_t (static
// and dynamic features of the static sequence c; W windows of M static dimensions), the c
// that maximises the likelihood solves  (W' U^-1 W) c = W' U^-1 mu  per dimension. The
// matrix is banded (half-width 2L for windows of half-width L), so it is factored as
// L D L' in O(T (2L)^2). HTS's edge rule: a dynamic row whose window has a non-zero
// coefficient past either end of the sequence gets zero precision.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "glossa/io/window.h"

namespace glossa::gen {

// Per frame, for each window k and static dimension m, mean and precision (1/variance; 0 =
// no information) of element k*M + m.
struct PdfSequence {
  int frames = 0, static_dim = 0, windows = 0;
  std::vector<double> mean, precision;  // frames x (windows * static_dim)

  std::size_t width() const { return static_cast<std::size_t>(windows) * static_cast<std::size_t>(static_dim); }
  double& mean_at(int t, int k, int m) {
    return mean[static_cast<std::size_t>(t) * width() + static_cast<std::size_t>(k * static_dim + m)];
  }
  double& prec_at(int t, int k, int m) {
    return precision[static_cast<std::size_t>(t) * width() + static_cast<std::size_t>(k * static_dim + m)];
  }
};

// The same pdfs in arrays the caller owns (frames x (windows * static_dim) each, row-major):
// the means, and the precisions or (precision null) the variances, positive (infinite: no
// information).
struct PdfView {
  int frames = 0, static_dim = 0, windows = 0;
  const double* mean = nullptr;
  const double* precision = nullptr;
  const double* variance = nullptr;
};

// Returns frames x static_dim. Throws glossa::Error if the windows do not match the pdfs or
// the normal equations are singular (a static dimension with no information at some frame).
std::vector<double> mlpg(const PdfSequence& pdfs, const std::vector<io::Window>& windows);
// Writes frames x static_dim into `out` (no allocation there: arrays from elsewhere, numpy's).
void mlpg(const PdfView& pdfs, const std::vector<io::Window>& windows, double* out);

// Straight from SPTK mlpg's input stream (below) to float32 frames x static_dim in `out`,
// without a copy of the pdfs between: what `mlpg` does in pdf mode. values: the stream's
// length in floats (whole frames are used). The same errors as pdfs_from_stream.
void mlpg_stream(const float* stream, std::size_t values, int static_dim, int windows, int input_type,
                 const std::vector<io::Window>& windows_used, float* out, const std::string& source);

// Fixed-lag generation from SPTK mlpg's input stream as it comes: next(frame) fills one frame
// of the stream (2 * static_dim * windows floats) and returns false at its end; put(c) takes
// the static_dim values of each output frame, in order. Frame t is put once frame t + lookahead
// is in: it solves the normal equations of the rows complete by then (to t + lookahead - 2L,
// for windows of half-width L) with nothing after them. The rest, at the end, are the exact
// (batch) solution's values. Memory is bounded by the look-ahead, not the stream. Throws
// glossa::Error for a look-ahead under 2L and the errors of pdfs_from_stream and mlpg.
void mlpg_lookahead(int static_dim, int windows, int input_type, const std::vector<io::Window>& windows_used, int lookahead,
                    const std::function<bool(float*)>& next, const std::function<void(const float*)>& put, const std::string& source);

// The pdfs of SPTK mlpg's input stream: per frame static_dim * windows means, then as many
// variances (input_type 0), inverse variances (1), or (2) means times inverse variances and
// the inverse variances. Whole frames only (a trailing part is ignored). Throws glossa::Error
// naming `source`, the frame and the element for a variance that is not positive (or an
// inverse variance that is negative).
PdfSequence pdfs_from_stream(const std::vector<float>& values, int static_dim, int windows, int input_type, const std::string& source);

// SPTK's regression windows (-r): delta of half-width l1, delta-delta of half-width l2.
std::vector<io::Window> regression_windows(int count, int l1, int l2);

}  // namespace glossa::gen
