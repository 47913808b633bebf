// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/io/mview_track.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>

#include <matio.h>
#include <zlib.h>

#include "glossa/io/byte_order.h"
#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"

namespace glossa::io {
namespace {

struct MatCloser {
  void operator()(mat_t* m) const { Mat_Close(m); }
};
struct VarFreer {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};

// The element count the dimensions claim; 0 if they overflow. A damaged file can claim more
// elements than it holds, so every reader below also checks against the bytes matio read.
std::size_t elements(const matvar_t* v) {
  std::size_t n = 1;
  for (int i = 0; i < v->rank; ++i) {
    if (v->dims[i] != 0 && n > SIZE_MAX / v->dims[i]) return 0;
    n *= v->dims[i];
  }
  return n;
}

// Elements of data_size bytes actually present.
std::size_t stored(const matvar_t* v) {
  if (!v->data || v->data_size <= 0) return 0;
  return std::min(elements(v), v->nbytes / static_cast<std::size_t>(v->data_size));
}

std::size_t class_size(matio_classes c) {
  switch (c) {
    case MAT_C_DOUBLE: return 8;
    case MAT_C_SINGLE:
    case MAT_C_INT32:
    case MAT_C_UINT32: return 4;
    case MAT_C_INT16:
    case MAT_C_UINT16: return 2;
    case MAT_C_INT8:
    case MAT_C_UINT8: return 1;
    default: return 0;
  }
}

// A struct array whose field pointers are all there (matio leaves data null for some damage).
bool whole_struct(const matvar_t* v) {
  const std::size_t fields = Mat_VarGetNumberOfFields(const_cast<matvar_t*>(v));
  const std::size_t n = elements(v);
  if (!v->data || fields == 0 || n == 0 || n > v->nbytes / sizeof(matvar_t*) / fields) return false;
  char* const* names = Mat_VarGetStructFieldnames(v);
  if (!names) return false;
  for (std::size_t f = 0; f < fields; ++f)
    if (!names[f]) return false;
  return true;
}

std::string char_field(const matvar_t* v) {
  if (!v || v->class_type != MAT_C_CHAR || !v->data) return "";
  std::string s;
  const std::size_t n = stored(v);
  if (v->data_size == 2) {
    auto* p = static_cast<const std::uint16_t*>(v->data);
    for (std::size_t i = 0; i < n; ++i) s += static_cast<char>(p[i] < 128 ? p[i] : '?');
  } else {
    auto* p = static_cast<const char*>(v->data);
    s.assign(p, n);
  }
  return s;
}

// Element k of a numeric array (column-major), as double; NaN if not numeric.
double numeric_at(const matvar_t* v, std::size_t k) {
  if (!v || k >= stored(v) || static_cast<std::size_t>(v->data_size) != class_size(v->class_type)) return NAN;
  switch (v->class_type) {
    case MAT_C_DOUBLE: return static_cast<const double*>(v->data)[k];
    case MAT_C_SINGLE: return static_cast<const float*>(v->data)[k];
    case MAT_C_INT8: return static_cast<const std::int8_t*>(v->data)[k];
    case MAT_C_UINT8: return static_cast<const std::uint8_t*>(v->data)[k];
    case MAT_C_INT16: return static_cast<const std::int16_t*>(v->data)[k];
    case MAT_C_UINT16: return static_cast<const std::uint16_t*>(v->data)[k];
    case MAT_C_INT32: return static_cast<const std::int32_t*>(v->data)[k];
    case MAT_C_UINT32: return static_cast<const std::uint32_t*>(v->data)[k];
    default: return NAN;
  }
}

// A compressed MAT-5 variable inflated whole; nullopt if its zlib stream is damaged or does not
// hold exactly the one variable its inner tag announces.
std::optional<std::string> inflate_variable(const unsigned char* data, std::size_t size, ByteOrder order) {
  constexpr std::size_t kMaxInflated = std::size_t{1} << 30;
  std::string out;
  z_stream z{};
  if (inflateInit(&z) != Z_OK) return std::nullopt;
  z.next_in = const_cast<unsigned char*>(data);
  z.avail_in = static_cast<uInt>(std::min<std::size_t>(size, kMaxInflated));
  int status = Z_OK;
  unsigned char chunk[65536];
  while (status == Z_OK && out.size() <= kMaxInflated) {
    z.next_out = chunk;
    z.avail_out = sizeof chunk;
    status = inflate(&z, Z_NO_FLUSH);
    out.append(reinterpret_cast<const char*>(chunk), sizeof chunk - z.avail_out);
    if (status == Z_BUF_ERROR || (status == Z_OK && z.avail_in == 0 && z.avail_out != 0)) break;
  }
  inflateEnd(&z);
  if (status != Z_STREAM_END || out.size() < 8) return std::nullopt;
  const auto* b = reinterpret_cast<const unsigned char*>(out.data());
  if (load<std::uint32_t>(b, order) != 14 || load<std::uint32_t>(b + 4, order) + std::size_t{8} != out.size()) return std::nullopt;
  return out.substr(8);
}

// matio allocates a variable for every element a struct or cell array claims, and trusts
// compressed data, before it knows whether the file holds them: a damaged file of 371 bytes
// made it take 2.3 GB (found by fuzz/mat_track). So each top-level variable is checked first:
// it must fit in the file, a compressed one must inflate cleanly to exactly what its tag
// announces, and a struct or cell array may not claim more elements than its bytes could
// describe (8 each at least).
// Arrays nested inside are left to matio.
void check_variables(const std::string& path) {
  const std::string file = read_file(path);
  const auto* b = reinterpret_cast<const unsigned char*>(file.data());
  // MVIEW writes MATLAB 5 files; matio's readers of version 4 and 7.3 (HDF5) files trust their
  // sizes even more (an 81-byte "version 4" file asked for gigabytes), so only version 5 is read.
  if (file.size() < 136 || (file.compare(126, 2, "IM") != 0 && file.compare(126, 2, "MI") != 0))
    throw Error(path, "", "not a MATLAB 5 MAT-file (MVIEW's format; version 4 and 7.3 files are not read)");
  const ByteOrder order = file.compare(126, 2, "IM") == 0 ? ByteOrder::little : ByteOrder::big;
  if (load<std::uint16_t>(b + 124, order) != 0x0100)
    throw Error(path, at_byte(124), "not a MATLAB 5 MAT-file (version 7.3 files are HDF5 and are not read)");
  for (std::size_t at = 128; at + 8 <= file.size();) {
    const auto type = load<std::uint32_t>(b + at, order);
    const std::size_t size = load<std::uint32_t>(b + at + 4, order);
    if (size > file.size() - at - 8)
      throw Error(path, at_byte(static_cast<long long>(at)),
                  "a variable of " + std::to_string(size) + " bytes runs past the end of the file");
    const std::size_t avail = size;
    const bool compressed = type == 15;
    std::string body;
    if (compressed) {
      auto inflated = inflate_variable(b + at + 8, avail, order);
      if (!inflated) throw Error(path, at_byte(static_cast<long long>(at)), "damaged compressed variable");
      body = std::move(*inflated);
    } else if (type == 14) {
      body = file.substr(at + 8, avail);
    }
    const auto* h = reinterpret_cast<const unsigned char*>(body.data());
    if (body.size() >= 24) {
      const unsigned array_class = load<std::uint32_t>(h + 8, order) & 0xff;
      const std::uint32_t dims_tag = load<std::uint32_t>(h + 16, order);
      const std::size_t dims_bytes = dims_tag >> 16 ? dims_tag >> 16 : load<std::uint32_t>(h + 20, order);
      const std::size_t dims_at = dims_tag >> 16 ? 20 : 24;
      double claimed = 1;
      for (std::size_t k = 0; k + 4 <= dims_bytes && dims_at + k + 4 <= body.size(); k += 4)
        claimed *= load<std::int32_t>(h + dims_at + k, order);
      if ((array_class == 1 || array_class == 2 || array_class == 3) && claimed > static_cast<double>(body.size()) / 8) {
        char count[32];  // the product of the dimensions may be beyond any integer type (even inf)
        std::snprintf(count, sizeof count, "%.6g", claimed);
        throw Error(path, at_byte(static_cast<long long>(at)),
                    std::string("a struct or cell array claims ") + count + " elements, more than the file holds");
      }
    }
    at += 8 + (compressed ? size : (size + 7) / 8 * 8);
  }
}

}  // namespace

Track read_mview_track(const std::string& path) {
  check_variables(path);
  std::unique_ptr<mat_t, MatCloser> mat(Mat_Open(path.c_str(), MAT_ACC_RDONLY));
  if (!mat) throw Error(path, "", "cannot open as a MATLAB file");
  for (;;) {
    std::unique_ptr<matvar_t, VarFreer> var(Mat_VarReadNext(mat.get()));
    if (!var) break;
    if (var->class_type != MAT_C_STRUCT || !whole_struct(var.get())) continue;
    const std::size_t n = elements(var.get());
    Track track;
    std::vector<std::vector<double>> columns;
    std::size_t rows = 0;
    for (std::size_t i = 0; i < n; ++i) {
      matvar_t* name = Mat_VarGetStructFieldByName(var.get(), "NAME", i);
      matvar_t* srate = Mat_VarGetStructFieldByName(var.get(), "SRATE", i);
      matvar_t* signal = Mat_VarGetStructFieldByName(var.get(), "SIGNAL", i);
      if (!name || !srate || !signal) continue;
      if (signal->rank != 2 || signal->dims[1] < 2) continue;  // audio and scalars
      if (stored(signal) < signal->dims[0] * signal->dims[1])
        throw Error(path, "", "sensor " + std::to_string(i + 1) + ": SIGNAL holds fewer values than its dimensions say");
      const double rate = numeric_at(srate, 0);
      const std::size_t r = signal->dims[0], cols = signal->dims[1];
      if (!(rate > 0)) continue;
      if (track.rate == 0) {
        track.rate = rate;
        rows = r;
      }
      if (rate != track.rate || r != rows) continue;
      const std::string sensor = char_field(name);
      for (std::size_t c = 0; c < cols; ++c) {
        static const char* const kAxes[] = {"_x", "_y", "_z"};
        track.names.push_back(sensor + (c < 3 ? std::string(kAxes[c]) : "_c" + std::to_string(c + 1)));
        std::vector<double> col(r);
        for (std::size_t t = 0; t < r; ++t) {
          col[t] = numeric_at(signal, c * r + t);
        }
        columns.push_back(std::move(col));
      }
    }
    if (columns.empty()) continue;
    track.data.resize(rows * columns.size());
    for (std::size_t t = 0; t < rows; ++t)
      for (std::size_t c = 0; c < columns.size(); ++c) track.data[t * columns.size() + c] = columns[c][t];
    if (rows == 0) throw Error(path, "", "sensor signals have no frames");
    return track;
  }
  throw Error(path, "", "no MVIEW struct array with NAME, SRATE and SIGNAL sensor fields");
}

}  // namespace glossa::io
