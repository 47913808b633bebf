// SPDX-License-Identifier: GPL-3.0-or-later
// Raw float32 streams: native byte order, frame after frame, no header (SPTK, hts_engine).
//
// This is what travels on pipes: `mlpg ... | tdeform ...`. The dimension is given by the
// user, so the only checks are that the stream holds whole frames of finite numbers.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace glossa::io {

// Reads a whole stream ("-" = stdin). Throws glossa::Error if its length is not a whole number
// of dim-float frames or a value is not finite (naming the byte offset).
std::vector<float> read_raw_floats(const std::string& path, int dim);

// The same stream, checked the same way, but a regular file is mapped (and its pages taken in
// one go) instead of copied: for the long pdf streams mlpg reads.
class MappedRawFloats {
 public:
  MappedRawFloats(const std::string& path, int dim);
  ~MappedRawFloats();
  MappedRawFloats(const MappedRawFloats&) = delete;
  MappedRawFloats& operator=(const MappedRawFloats&) = delete;
  const float* data() const { return data_; }
  std::size_t size() const { return size_; }

 private:
  std::vector<float> copy_;  // a pipe's floats
  void* map_ = nullptr;
  std::size_t mapped_ = 0;
  const float* data_ = nullptr;
  std::size_t size_ = 0;
};

// Writes frames x dim floats; "-" = stdout. Files are written atomically.
void write_raw_floats(const std::string& path, const std::vector<float>& data);

// Frame-at-a-time reader for long pipes.
class RawFrameReader {
 public:
  RawFrameReader(const std::string& path, int dim);
  ~RawFrameReader();
  RawFrameReader(const RawFrameReader&) = delete;
  RawFrameReader& operator=(const RawFrameReader&) = delete;
  // Fills frame (dim floats); false at a clean end of stream. Throws on a partial frame.
  bool next(float* frame);
  long long frames_read() const { return frames_; }

 private:
  std::string path_;
  int dim_;
  std::FILE* file_;
  long long frames_ = 0;
};

}  // namespace glossa::io
