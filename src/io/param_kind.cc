// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/io/param_kind.h"

#include <array>

#include "glossa/util/error.h"

namespace glossa::io {
namespace {

constexpr std::array<const char*, 13> kBaseNames = {"WAVEFORM", "LPC",     "LPREFC", "LPCEPSTRA", "LPDELCEP", "IREFC", "MFCC",
                                                    "FBANK",    "MELSPEC", "USER",   "DISCRETE",  "PLP",      "ANON"};

struct QualName {
  char letter;
  std::uint16_t bit;
};
// HTK's own order when it prints a kind.
constexpr std::array<QualName, 8> kQuals = {
    {{'E', qual::E}, {'D', qual::D}, {'N', qual::N}, {'A', qual::A}, {'C', qual::C}, {'K', qual::K}, {'Z', qual::Z}, {'0', qual::Zero}}};

}  // namespace

bool ParamKind::stored_as_shorts() const {
  BaseKind b = base();
  return has(qual::C) || b == BaseKind::waveform || b == BaseKind::discrete || b == BaseKind::irefc;
}

std::string ParamKind::to_string() const {
  auto b = static_cast<std::size_t>(code & qual::base_mask);
  std::string s = b < kBaseNames.size() ? kBaseNames[b] : "KIND" + std::to_string(b);
  for (auto q : kQuals)
    if (has(q.bit)) {
      s += '_';
      s += q.letter;
    }
  return s;
}

ParamKind ParamKind::parse(std::string_view text) {
  std::string_view base = text;
  std::uint16_t code = 0;
  while (base.size() > 2 && base[base.size() - 2] == '_') {
    char letter = base.back();
    bool found = false;
    for (auto q : kQuals)
      if (q.letter == letter) {
        code |= q.bit;
        found = true;
      }
    if (!found) throw Error("parameter kind '" + std::string(text) + "': unknown qualifier _" + letter);
    base.remove_suffix(2);
  }
  for (std::size_t i = 0; i < kBaseNames.size(); ++i)
    if (base == kBaseNames[i]) return {static_cast<std::uint16_t>(code | i)};
  throw Error("parameter kind '" + std::string(text) + "': unknown base kind " + std::string(base));
}

}  // namespace glossa::io
