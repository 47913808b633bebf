// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/util/zeroed_buffer.h"

#include <sys/mman.h>

#include <cstdint>
#include <new>

namespace glossa {

namespace {
constexpr std::size_t kHuge = std::size_t{2} << 20;
}

ZeroedBuffer::ZeroedBuffer(std::size_t bytes) {
  if (bytes == 0) bytes = 1;
  // Room to start at a 2 MiB boundary, so the whole array can be huge pages.
  mapped_ = bytes + (bytes >= kHuge ? kHuge : 0);
  map_ = mmap(nullptr, mapped_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (map_ == MAP_FAILED) throw std::bad_alloc();
  auto at = reinterpret_cast<std::uintptr_t>(map_);
  if (bytes >= kHuge) {
    at = (at + kHuge - 1) & ~(kHuge - 1);
    madvise(reinterpret_cast<void*>(at), bytes, MADV_HUGEPAGE);  // advice: a kernel without it pages as usual
  }
  data_ = reinterpret_cast<void*>(at);
}

ZeroedBuffer::~ZeroedBuffer() { munmap(map_, mapped_); }

}  // namespace glossa
