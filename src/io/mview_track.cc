#include "glossa/io/mview_track.h"

#include <cmath>
#include <cstdint>
#include <memory>

#include <matio.h>

#include "glossa/util/error.h"

namespace glossa::io {
namespace {

struct MatCloser {
  void operator()(mat_t* m) const { Mat_Close(m); }
};
struct VarFreer {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};

std::size_t elements(const matvar_t* v) {
  std::size_t n = 1;
  for (int i = 0; i < v->rank; ++i) n *= v->dims[i];
  return n;
}

std::string char_field(const matvar_t* v) {
  if (!v || v->class_type != MAT_C_CHAR || !v->data) return "";
  std::string s;
  const std::size_t n = elements(v);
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
  if (!v || !v->data || k >= elements(v)) return NAN;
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

}  // namespace

Track read_mview_track(const std::string& path) {
  std::unique_ptr<mat_t, MatCloser> mat(Mat_Open(path.c_str(), MAT_ACC_RDONLY));
  if (!mat) throw Error(path, "", "cannot open as a MATLAB file");
  for (;;) {
    std::unique_ptr<matvar_t, VarFreer> var(Mat_VarReadNext(mat.get()));
    if (!var) break;
    if (var->class_type != MAT_C_STRUCT) continue;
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
