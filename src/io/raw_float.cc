// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/io/raw_float.h"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "glossa/util/atomic_file.h"
#include "glossa/util/error.h"

namespace glossa::io {
namespace {

// A stream of `bytes` must be whole dim-float frames of finite numbers.
void check_stream(const std::string& path, const float* data, std::size_t bytes, int dim) {
  const std::size_t frame_bytes = 4 * static_cast<std::size_t>(dim);
  if (bytes % frame_bytes != 0)
    throw Error(path, at_byte(static_cast<long long>(bytes - bytes % frame_bytes)),
                "stream of " + std::to_string(bytes) + " bytes is not a whole number of " + std::to_string(dim) + "-float frames");
  // An all-ones exponent is inf or nan: one test over the bits, without a branch per value.
  const std::size_t n = bytes / 4;
  const auto* bits = reinterpret_cast<const std::uint32_t*>(data);
  std::uint32_t any = 0;
  for (std::size_t i = 0; i < n; ++i) any |= static_cast<std::uint32_t>((bits[i] & 0x7f800000u) == 0x7f800000u);
  if (!any) return;
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(data[i]))
      throw Error(path, at_byte(static_cast<long long>(4 * i)), "value is not a finite number (frame " + std::to_string(i / dim) + ")");
}

}  // namespace

std::vector<float> read_raw_floats(const std::string& path, int dim) {
  if (dim <= 0) throw Error(path, "", "frame dimension must be positive");
  std::FILE* f = path == "-" ? stdin : std::fopen(path.c_str(), "rb");
  if (!f) throw Error(path, "", std::string("cannot open: ") + std::strerror(errno));
  // Straight into the floats: the file's size when it has one, else doubling for a pipe.
  std::vector<float> data;
  struct stat st {};
  std::size_t capacity = fstat(fileno(f), &st) == 0 && S_ISREG(st.st_mode) ? static_cast<std::size_t>(st.st_size) / 4 + 1 : 1 << 16;
  data.resize(capacity);
  std::size_t bytes = 0;
  for (;;) {
    char* at = reinterpret_cast<char*>(data.data()) + bytes;
    const std::size_t room = data.size() * 4 - bytes;
    const std::size_t n = std::fread(at, 1, room, f);
    bytes += n;
    if (n < room) break;
    data.resize(data.size() * 2);
  }
  const int e = std::ferror(f) ? (errno ? errno : EIO) : 0;
  if (f != stdin) std::fclose(f);
  if (e) throw Error(path, "", std::string("cannot read: ") + std::strerror(e));
  data.resize(bytes / 4);
  check_stream(path, data.data(), bytes, dim);
  return data;
}

MappedRawFloats::MappedRawFloats(const std::string& path, int dim) {
  if (dim <= 0) throw Error(path, "", "frame dimension must be positive");
  struct stat st {};
  const int fd = path == "-" ? -1 : open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd >= 0 && fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
    mapped_ = static_cast<std::size_t>(st.st_size);
    map_ = mmap(nullptr, mapped_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    close(fd);
    if (map_ == MAP_FAILED) {
      map_ = nullptr;
      throw Error(path, "", std::string("cannot map: ") + std::strerror(errno));
    }
    data_ = static_cast<const float*>(map_);
    try {
      check_stream(path, data_, mapped_, dim);
    } catch (...) {
      munmap(map_, mapped_);
      throw;
    }
    size_ = mapped_ / 4;
    return;
  }
  if (fd >= 0) close(fd);
  copy_ = read_raw_floats(path, dim);
  data_ = copy_.data();
  size_ = copy_.size();
}

MappedRawFloats::~MappedRawFloats() {
  if (map_) munmap(map_, mapped_);
}

void write_raw_floats(const std::string& path, const std::vector<float>& data) {
  AtomicFile out(path);
  out.write(data.data(), data.size() * sizeof(float));
  out.commit();
}

RawFrameReader::RawFrameReader(const std::string& path, int dim) : path_(path), dim_(dim) {
  if (dim <= 0) throw Error(path, "", "frame dimension must be positive");
  file_ = path == "-" ? stdin : std::fopen(path.c_str(), "rb");
  if (!file_) throw Error(path, "", std::string("cannot open: ") + std::strerror(errno));
}

RawFrameReader::~RawFrameReader() {
  if (file_ && file_ != stdin) std::fclose(file_);
}

bool RawFrameReader::next(float* frame) {
  const std::size_t want = static_cast<std::size_t>(dim_);
  std::size_t got = std::fread(frame, sizeof(float), want, file_);
  if (got == 0 && std::feof(file_)) return false;
  if (got != want) {
    if (std::ferror(file_)) throw Error(path_, "", std::string("cannot read: ") + std::strerror(errno));
    throw Error(
        path_, at_byte(frames_ * 4 * dim_),
        "stream ends inside frame " + std::to_string(frames_) + " (" + std::to_string(got) + " of " + std::to_string(dim_) + " floats)");
  }
  for (std::size_t j = 0; j < want; ++j)
    if (!std::isfinite(frame[j]))
      throw Error(path_, at_byte((frames_ * dim_ + static_cast<long long>(j)) * 4),
                  "value is not a finite number (frame " + std::to_string(frames_) + ")");
  ++frames_;
  return true;
}

}  // namespace glossa::io
