// SPDX-License-Identifier: GPL-3.0-or-later
// A large zero-filled array straight from the kernel: anonymous memory comes zeroed, so
// nothing is written twice, and on a kernel that backs advised regions with 2 MiB pages it
// takes one page fault per 2 MiB instead of one per 4 KiB (tens of megabytes of band matrix
// for a long utterance otherwise cost thousands of faults).
#pragma once

#include <cstddef>

namespace glossa {

class ZeroedBuffer {
 public:
  explicit ZeroedBuffer(std::size_t bytes);
  ~ZeroedBuffer();
  ZeroedBuffer(const ZeroedBuffer&) = delete;
  ZeroedBuffer& operator=(const ZeroedBuffer&) = delete;

  void* data() const { return data_; }
  template <class T>
  T* as() const {
    return static_cast<T*>(data_);
  }

 private:
  void* map_ = nullptr;
  void* data_ = nullptr;
  std::size_t mapped_ = 0;
};

}  // namespace glossa
