// SPDX-License-Identifier: GPL-3.0-or-later
// HTK parameter kinds: a base kind in the low 6 bits and qualifier bits above it.
//
// Codes as in the HTK book (octal): WAVEFORM 0 ... USER 9, DISCRETE 10, PLP 11, ANON 12;
// _E 0100, _N 0200, _D 0400, _A 01000, _C 02000, _Z 04000, _K 010000, _0 020000.
// Strings look like "USER_D_A" or "MFCC_0_D_A_Z".
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace glossa::io {

enum class BaseKind : std::uint16_t {
  waveform = 0,
  lpc = 1,
  lprefc = 2,
  lpcepstra = 3,
  lpdelcep = 4,
  irefc = 5,
  mfcc = 6,
  fbank = 7,
  melspec = 8,
  user = 9,
  discrete = 10,
  plp = 11,
  anon = 12
};

namespace qual {
constexpr std::uint16_t E = 0100, N = 0200, D = 0400, A = 01000, C = 02000, Z = 04000, K = 010000, Zero = 020000;
constexpr std::uint16_t base_mask = 077;
}  // namespace qual

struct ParamKind {
  std::uint16_t code = static_cast<std::uint16_t>(BaseKind::user);

  BaseKind base() const { return static_cast<BaseKind>(code & qual::base_mask); }
  bool has(std::uint16_t q) const { return (code & q) != 0; }
  ParamKind with(std::uint16_t q) const { return {static_cast<std::uint16_t>(code | q)}; }
  ParamKind without(std::uint16_t q) const { return {static_cast<std::uint16_t>(code & ~q)}; }
  // Number of blocks per frame: 1 + _D + _A.
  int blocks() const { return 1 + (has(qual::D) ? 1 : 0) + (has(qual::A) ? 1 : 0); }
  // Frames of WAVEFORM, DISCRETE and IREFC are 16-bit integers, as are compressed frames.
  bool stored_as_shorts() const;
  bool valid_base() const { return (code & qual::base_mask) <= 12; }

  std::string to_string() const;
  // Throws glossa::Error (naming the text) on an unknown base kind or qualifier.
  static ParamKind parse(std::string_view text);
  friend bool operator==(ParamKind a, ParamKind b) { return a.code == b.code; }
};

}  // namespace glossa::io
