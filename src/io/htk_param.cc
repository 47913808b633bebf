// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/io/htk_param.h"

#include <cmath>
#include <limits>

#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"

namespace glossa::io {
namespace {

constexpr std::size_t kHeaderBytes = 12;

const unsigned char* bytes_of(std::string_view s) { return reinterpret_cast<const unsigned char*>(s.data()); }

struct Header {
  std::int32_t n_samples;
  std::int32_t sample_period;
  std::int16_t sample_size;
  std::uint16_t kind;
};

Header load_header(std::string_view bytes, ByteOrder order) {
  const unsigned char* p = bytes_of(bytes);
  return {load<std::int32_t>(p, order), load<std::int32_t>(p + 4, order), load<std::int16_t>(p + 8, order),
          load<std::uint16_t>(p + 10, order)};
}

// Bytes the header promises, or -1 if the header cannot describe any file.
long long expected_size(const Header& h) {
  if (h.n_samples < 0 || h.sample_period <= 0 || h.sample_size <= 0) return -1;
  ParamKind kind{h.kind};
  return static_cast<long long>(kHeaderBytes) + static_cast<long long>(h.n_samples) * h.sample_size + (kind.has(qual::K) ? 2 : 0);
}

const char* order_name(ByteOrder o) { return o == ByteOrder::big ? "big-endian" : "little-endian"; }

// Checks that the qualifiers fit the number of values per frame.
void check_kind(ParamKind kind, int dim, const std::string& name) {
  const std::string place = at_byte(10);
  if (!kind.valid_base()) throw Error(name, place, "unknown parameter kind code " + std::to_string(kind.code));
  if (kind.has(qual::A) && !kind.has(qual::D)) throw Error(name, place, "parameter kind " + kind.to_string() + " has _A without _D");
  if (kind.has(qual::N) && !(kind.has(qual::E) || kind.has(qual::Zero)))
    throw Error(name, place, "parameter kind " + kind.to_string() + " has _N without _E or _0");
  if (kind.base() == BaseKind::waveform && (dim != 1 || kind.has(qual::C)))
    throw Error(name, at_byte(8), "WAVEFORM needs sampSize 2 and no _C, got " + std::to_string(dim) + " values per frame");
  if (kind.base() == BaseKind::irefc && kind.has(qual::C))
    throw Error(name, at_byte(10), "IREFC is stored as 16-bit integers already: _C does not apply to it");
  int blocks = kind.blocks();
  int full = dim + (kind.has(qual::N) ? 1 : 0);
  if (blocks > 1 && full % blocks != 0)
    throw Error(name, at_byte(8),
                "sampSize gives " + std::to_string(dim) + " values per frame, which does not split into " + std::to_string(blocks) +
                    " equal blocks as " + kind.to_string() + " requires");
}

}  // namespace

std::uint16_t htk_crcc(std::string_view bytes, ByteOrder order) {
  std::uint64_t crc = 0;
  const unsigned char* p = bytes_of(bytes);
  for (std::size_t i = 0; i + 1 < bytes.size(); i += 2) crc = (crc * 65536 + load<std::uint16_t>(p + i, order)) % 36897;
  return static_cast<std::uint16_t>(crc);
}

ParamFile decode_param_file(std::string_view bytes, const std::string& name, const ParamReadOptions& options) {
  const ByteOrder order = options.order;
  if (bytes.empty()) throw Error(name, at_byte(0), "empty file, expected a 12-byte HTK header");
  if (bytes.size() < kHeaderBytes)
    throw Error(name, at_byte(static_cast<long long>(bytes.size())), "file ends inside the 12-byte HTK header");
  Header h = load_header(bytes, order);
  const long long size = static_cast<long long>(bytes.size());
  if (expected_size(h) != size) {
    // Say so when the other byte order explains the file: the usual mistake.
    ByteOrder other = order == ByteOrder::big ? ByteOrder::little : ByteOrder::big;
    if (expected_size(load_header(bytes, other)) == size)
      throw Error(name, at_byte(0),
                  std::string("header does not match the file size when read ") + order_name(order) + ", but does when read " +
                      order_name(other) +
                      (other == native_order() ? " (natural byte order: use --natural)" : " (use big-endian, the HTK default)"));
    if (h.n_samples < 0) throw Error(name, at_byte(0), "nSamples is negative (" + std::to_string(h.n_samples) + ")");
    if (h.sample_period <= 0) throw Error(name, at_byte(4), "sampPeriod must be positive, got " + std::to_string(h.sample_period));
    if (h.sample_size <= 0) throw Error(name, at_byte(8), "sampSize must be positive, got " + std::to_string(h.sample_size));
    const long long want = expected_size(h);
    throw Error(name, at_byte(want < size ? want : size),
                "header promises " + std::to_string(h.n_samples) + " frames of " + std::to_string(h.sample_size) + " bytes (" +
                    std::to_string(want) + " bytes with the header), file has " + std::to_string(size) + " bytes" +
                    (want > size ? ": truncated" : ": trailing data"));
  }

  ParamKind stored{h.kind};
  const bool shorts = stored.stored_as_shorts();
  const int unit = shorts ? 2 : 4;
  if (h.sample_size % unit != 0)
    throw Error(name, at_byte(8),
                "sampSize " + std::to_string(h.sample_size) + " is not a multiple of " + std::to_string(unit) + " as " +
                    stored.to_string() + " requires");
  const int dim = h.sample_size / unit;
  check_kind(stored, dim, name);

  std::string_view body = bytes.substr(kHeaderBytes);
  if (stored.has(qual::K)) {
    std::string_view data = body.substr(0, body.size() - 2);
    auto stored_crc = load<std::uint16_t>(bytes_of(body) + data.size(), order);
    auto crc = htk_crcc(data, order);
    if (crc != stored_crc)
      throw Error(name, at_byte(size - 2), "CRC mismatch: file says " + std::to_string(stored_crc) + ", data gives " + std::to_string(crc));
    body = data;
  }

  ParamFile out;
  out.sample_period = h.sample_period;
  out.kind = stored.without(qual::C).without(qual::K);
  out.dim = dim;
  const unsigned char* p = bytes_of(body);
  std::size_t frames = static_cast<std::size_t>(h.n_samples);
  if (stored.has(qual::C)) {
    // A and B take 2 * dim floats = 4 samples of dim shorts.
    if (frames < 4) throw Error(name, at_byte(0), "compressed file needs at least 4 samples for A and B, has " + std::to_string(frames));
    std::vector<float> a(dim), b(dim);
    for (int j = 0; j < dim; ++j) {
      a[j] = load<float>(p + 4 * j, order);
      b[j] = load<float>(p + 4 * (dim + j), order);
      if (!std::isfinite(a[j]) || a[j] == 0.0f || !std::isfinite(b[j]))
        throw Error(name, at_byte(static_cast<long long>(kHeaderBytes) + 4 * j),
                    "compression scale A[" + std::to_string(j) + "] must be finite and non-zero");
    }
    frames -= 4;
    p += 8 * dim;
    out.data.resize(frames * dim);
    for (std::size_t i = 0; i < out.data.size(); ++i) {
      auto x = load<std::int16_t>(p + 2 * i, order);
      std::size_t j = i % dim;
      out.data[i] = (static_cast<float>(x) + b[j]) / a[j];
    }
    return out;
  }
  out.data.resize(frames * dim);
  if (shorts) {
    const bool irefc = stored.base() == BaseKind::irefc;
    for (std::size_t i = 0; i < out.data.size(); ++i) {
      float x = static_cast<float>(load<std::int16_t>(p + 2 * i, order));
      out.data[i] = irefc ? x / 32767.0f : x;
    }
    if (irefc)
      out.kind = ParamKind{static_cast<std::uint16_t>((out.kind.code & ~qual::base_mask) | static_cast<std::uint16_t>(BaseKind::lprefc))};
  } else {
    for (std::size_t i = 0; i < out.data.size(); ++i) {
      out.data[i] = load<float>(p + 4 * i, order);
      if (!std::isfinite(out.data[i]))
        throw Error(name, at_byte(static_cast<long long>(kHeaderBytes + 4 * i)),
                    "value is not a finite number (frame " + std::to_string(i / dim) + ", dimension " + std::to_string(i % dim) + ")");
    }
  }
  return out;
}

ParamFile read_param_file(const std::string& path, const ParamReadOptions& options) {
  return decode_param_file(read_file(path), path, options);
}

std::string encode_param_file(const ParamFile& file, const ParamWriteOptions& options) {
  if (file.dim <= 0) throw Error("cannot write a parameter file with " + std::to_string(file.dim) + " values per frame");
  if (file.data.size() % static_cast<std::size_t>(file.dim) != 0) throw Error("parameter data is not a whole number of frames");
  if (file.kind.has(qual::C)) throw Error("writing compressed (_C) parameter files is not supported");
  ParamKind kind = file.kind.without(qual::K);
  if (options.crc) kind = kind.with(qual::K);
  const bool shorts = kind.stored_as_shorts();
  const int unit = shorts ? 2 : 4;
  const long long sample_size = static_cast<long long>(file.dim) * unit;
  const std::size_t frames = file.frames();
  if (sample_size > std::numeric_limits<std::int16_t>::max())
    throw Error("frames of " + std::to_string(sample_size) + " bytes do not fit HTK's 16-bit sampSize");
  if (frames > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) throw Error("too many frames for HTK's 32-bit nSamples");
  if (file.sample_period <= 0) throw Error("sample period must be positive");
  check_kind(kind, file.dim, "(output)");

  std::string out(kHeaderBytes + file.data.size() * unit + (options.crc ? 2 : 0), '\0');
  auto* p = reinterpret_cast<unsigned char*>(out.data());
  store<std::int32_t>(p, static_cast<std::int32_t>(frames), options.order);
  store<std::int32_t>(p + 4, file.sample_period, options.order);
  store<std::int16_t>(p + 8, static_cast<std::int16_t>(sample_size), options.order);
  store<std::uint16_t>(p + 10, kind.code, options.order);
  p += kHeaderBytes;
  for (std::size_t i = 0; i < file.data.size(); ++i) {
    float v = file.data[i];
    if (!std::isfinite(v)) throw Error("value " + std::to_string(i) + " is not a finite number");
    if (shorts) {
      float scaled = kind.base() == BaseKind::irefc ? v * 32767.0f : v;
      if (scaled < -32768.0f || scaled > 32767.0f) throw Error("value out of 16-bit range for " + kind.to_string());
      store<std::int16_t>(p + 2 * i, static_cast<std::int16_t>(std::lround(scaled)), options.order);
    } else {
      store<float>(p + 4 * i, v, options.order);
    }
  }
  if (options.crc) {
    std::string_view data(out.data() + kHeaderBytes, file.data.size() * unit);
    store<std::uint16_t>(reinterpret_cast<unsigned char*>(out.data()) + out.size() - 2, htk_crcc(data, options.order), options.order);
  }
  return out;
}

void write_param_file(const std::string& path, const ParamFile& file, const ParamWriteOptions& options) {
  std::string bytes;
  try {
    bytes = encode_param_file(file, options);
  } catch (const Error& e) {
    throw Error(path, "", e.what());
  }
  write_file(path, bytes);
}

}  // namespace glossa::io
