// SPDX-License-Identifier: GPL-3.0-or-later
// Byte order of binary files: HTK writes big-endian unless natural order is asked for.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>

namespace glossa::io {

enum class ByteOrder { big, little };

constexpr ByteOrder native_order() { return std::endian::native == std::endian::little ? ByteOrder::little : ByteOrder::big; }

inline std::uint16_t swap16(std::uint16_t v) { return static_cast<std::uint16_t>((v >> 8) | (v << 8)); }
inline std::uint32_t swap32(std::uint32_t v) { return (v >> 24) | ((v >> 8) & 0xff00u) | ((v << 8) & 0xff0000u) | (v << 24); }

// Loads a value stored in the given byte order at p.
template <class T>
T load(const unsigned char* p, ByteOrder order) {
  static_assert(sizeof(T) == 2 || sizeof(T) == 4);
  if constexpr (sizeof(T) == 2) {
    std::uint16_t u;
    std::memcpy(&u, p, 2);
    if (order != native_order()) u = swap16(u);
    return std::bit_cast<T>(u);
  } else {
    std::uint32_t u;
    std::memcpy(&u, p, 4);
    if (order != native_order()) u = swap32(u);
    return std::bit_cast<T>(u);
  }
}

// Stores a value in the given byte order at p.
template <class T>
void store(unsigned char* p, T value, ByteOrder order) {
  static_assert(sizeof(T) == 2 || sizeof(T) == 4);
  if constexpr (sizeof(T) == 2) {
    auto u = std::bit_cast<std::uint16_t>(value);
    if (order != native_order()) u = swap16(u);
    std::memcpy(p, &u, 2);
  } else {
    auto u = std::bit_cast<std::uint32_t>(value);
    if (order != native_order()) u = swap32(u);
    std::memcpy(p, &u, 4);
  }
}

}  // namespace glossa::io
