// SPDX-License-Identifier: GPL-3.0-or-later
// HTK parameter files (the format of HCopy's output and of HTS's training data).
//
// Layout: a 12-byte header — nSamples int32, sampPeriod int32 (100 ns units), sampSize int16
// (bytes per frame), parmKind int16 — then nSamples frames; big-endian unless natural order is
// asked for (HTK's NATURALREADORDER / NATURALWRITEORDER). Float kinds store float32 values;
// WAVEFORM, DISCRETE and IREFC store int16. _C (compressed) stores int16 x with per-dimension
// float vectors A and B first (counted as 4 extra samples): value = (x + B) / A. _K appends a
// 16-bit checksum of the data, HTK's CRCC: crc = (crc * 65536 + u16) mod 36897 over the data
// in file order.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "glossa/io/byte_order.h"
#include "glossa/io/param_kind.h"

namespace glossa::io {

struct ParamFile {
  std::int32_t sample_period = 50000;  // 100 ns units; 50000 = 5 ms = 200 Hz
  ParamKind kind;                      // content kind: storage qualifiers _C and _K removed
  int dim = 0;                         // values per frame
  std::vector<float> data;             // frames() x dim, row-major

  std::size_t frames() const { return dim > 0 ? data.size() / static_cast<std::size_t>(dim) : 0; }
  const float* frame(std::size_t t) const { return data.data() + t * static_cast<std::size_t>(dim); }
  float* frame(std::size_t t) { return data.data() + t * static_cast<std::size_t>(dim); }
  double rate_hz() const { return 1e7 / sample_period; }
};

struct ParamReadOptions {
  ByteOrder order = ByteOrder::big;  // natural order: native_order()
};

struct ParamWriteOptions {
  ByteOrder order = ByteOrder::big;
  bool crc = false;  // append the _K checksum
};

// Throws glossa::Error naming the file and the byte offset on any inconsistency: truncated or
// oversized file, header fields out of range, a kind that does not fit sampSize, a bad CRC.
ParamFile read_param_file(const std::string& path, const ParamReadOptions& options = {});
ParamFile decode_param_file(std::string_view bytes, const std::string& name, const ParamReadOptions& options = {});

// Writes atomically (temporary name, then rename); "-" is stdout.
void write_param_file(const std::string& path, const ParamFile& file, const ParamWriteOptions& options = {});
std::string encode_param_file(const ParamFile& file, const ParamWriteOptions& options = {});

// HTK's CRCC over bytes holding 16-bit units in the given order.
std::uint16_t htk_crcc(std::string_view bytes, ByteOrder order);

}  // namespace glossa::io
