// SPDX-License-Identifier: GPL-3.0-or-later
// Praat TextGrid files, long ("xmin = 0") or short text form, UTF-8 or UTF-16 with a BOM.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace glossa::io {

struct TextGridInterval {
  double xmin = 0, xmax = 0;  // seconds
  std::string text;
};

struct TextGridTier {
  std::string tier_class;  // "IntervalTier" or "TextTier"
  std::string name;
  double xmin = 0, xmax = 0;
  std::vector<TextGridInterval> items;  // a TextTier's points have xmin == xmax
};

struct TextGrid {
  double xmin = 0, xmax = 0;
  std::vector<TextGridTier> tiers;
  const TextGridTier* tier(std::string_view name) const;
};

TextGrid parse_textgrid(std::string_view bytes, const std::string& name);
TextGrid read_textgrid(const std::string& path);

}  // namespace glossa::io
