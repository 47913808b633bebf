// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/util/text.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>

namespace glossa {

namespace {

constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// n * 10^p as one correctly rounded operation (|p| <= 22, n < 2^53: both exact)
double scaled(double n, int p) { return p >= 0 ? n * kPow10[p] : n / kPow10[-p]; }

// Clinger's fast path: a decimal of at most 15 digits is exact in a double, and so is a power
// of ten up to 1e22, so their product or quotient is one correctly rounded operation, the
// value from_chars gives. HTK's "%e" numbers (7 digits) all take it. Anything else (more
// digits, a far exponent, inf, a stray character) is left to from_chars.
std::optional<double> fast_decimal(std::string_view t) {
  std::size_t i = 0;
  const bool negative = i < t.size() && t[i] == '-';
  if (negative) ++i;
  auto digit = [&](std::size_t k) { return k < t.size() && t[k] >= '0' && t[k] <= '9'; };
  if (!digit(i)) return std::nullopt;
  std::uint64_t m = 0;
  int digits = 0, scale = 0;  // significant digits taken; digits after the point
  for (; digit(i); ++i)
    if (digits > 0 || t[i] != '0') m = m * 10 + static_cast<std::uint64_t>(t[i] - '0'), ++digits;
  if (i < t.size() && t[i] == '.') {
    if (!digit(++i)) return std::nullopt;
    for (; digit(i); ++i, ++scale)
      if (digits > 0 || t[i] != '0') m = m * 10 + static_cast<std::uint64_t>(t[i] - '0'), ++digits;
  }
  if (digits > 15) return std::nullopt;
  int e = 0;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    const bool eneg = i < t.size() && t[i] == '-';
    if (i < t.size() && (t[i] == '-' || t[i] == '+')) ++i;
    if (!digit(i)) return std::nullopt;
    for (int n = 0; digit(i); ++i, ++n) {
      if (n == 4) return std::nullopt;
      e = e * 10 + (t[i] - '0');
    }
    if (eneg) e = -e;
  }
  if (i != t.size()) return std::nullopt;
  const int p = e - scale;
  if (m != 0 && (p < -22 || p > 22)) return std::nullopt;
  const double v = m == 0 ? 0.0 : scaled(static_cast<double>(m), p);
  return negative ? -v : v;
}

}  // namespace

// Two decimals of at most 15 digits lie further apart than a double's rounding interval, so at
// most one of them reads as v: if the 15-digit rounding of v reads back as v, it is that one,
// and its digits without the trailing zeros are the shortest text (to_chars has no other to
// choose). The scaled product is within an eighth of a unit of the exact one, so its rounding is
// the 15-digit rounding whenever that reads back.
char* to_chars_scientific(char* first, char* last, double v) {
  // within [1e-7, 1e35) the exponent e, off by one at most from log10's rounding, keeps both
  // 10^(14 - e) and 10^(e - 14) within the exact powers (1e22)
  const double a = std::abs(v);
  if (std::isfinite(v) && a >= 1e-7 && a < 1e35) {
    int e = static_cast<int>(std::floor(std::log10(a)));
    double m = scaled(a, 14 - e);
    if (m >= 1e15) m = scaled(a, 14 - ++e);
    if (m < 1e14) m = scaled(a, 14 - --e);
    const long long n = std::llround(m);
    if (n >= 100000000000000LL && n < 1000000000000000LL && scaled(static_cast<double>(n), e - 14) == a) {
      char digits[16];
      long long r = n;
      for (int i = 14; i >= 0; --i, r /= 10) digits[i] = static_cast<char>('0' + r % 10);
      int k = 15;
      while (k > 1 && digits[k - 1] == '0') --k;
      char* p = first;
      if (v < 0) *p++ = '-';
      *p++ = digits[0];
      if (k > 1) {
        *p++ = '.';
        for (int i = 1; i < k; ++i) *p++ = digits[i];
      }
      *p++ = 'e';
      *p++ = e < 0 ? '-' : '+';
      const int x = e < 0 ? -e : e;
      if (x >= 100) *p++ = static_cast<char>('0' + x / 100);
      *p++ = static_cast<char>('0' + x / 10 % 10);
      *p++ = static_cast<char>('0' + x % 10);
      return p;
    }
  }
  return std::to_chars(first, last, v, std::chars_format::scientific).ptr;
}

std::optional<double> parse_double(std::string_view token) {
  if (token.empty()) return std::nullopt;
  if (token.front() == '+') token.remove_prefix(1);
  if (auto v = fast_decimal(token)) return v;
  double v = 0;
  auto [p, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || p != token.data() + token.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<long long> parse_int(std::string_view token) {
  if (token.empty()) return std::nullopt;
  if (token.front() == '+') token.remove_prefix(1);
  long long v = 0;
  auto [p, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || p != token.data() + token.size()) return std::nullopt;
  return v;
}

std::optional<double> parse_double_or_nan(std::string_view token) {
  std::string l = lower(token);
  if (l.empty() || l == "nan" || l == "na" || l == "-nan") return std::numeric_limits<double>::quiet_NaN();
  return parse_double(token);
}

std::vector<std::string_view> split_blanks(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

void skip_space(std::string_view text, std::size_t& i, long& line, std::string_view also) {
  for (; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n')
      ++line;
    else if (!std::isspace(static_cast<unsigned char>(c)) && also.find(c) == std::string_view::npos)
      return;
  }
}

std::vector<std::string_view> split_on(std::string_view line, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    std::size_t end = line.find(sep, start);
    if (end == std::string_view::npos) {
      out.push_back(trim(line.substr(start)));
      break;
    }
    out.push_back(trim(line.substr(start, end - start)));
    start = end + 1;
  }
  return out;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool ends_with_ci(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && lower(s.substr(s.size() - suffix.size())) == lower(suffix);
}

std::string extension_of(std::string_view path) {
  auto slash = path.rfind('/');
  auto name = slash == std::string_view::npos ? path : path.substr(slash + 1);
  auto dot = name.rfind('.');
  if (dot == std::string_view::npos || dot == 0) return "";
  return lower(name.substr(dot + 1));
}

std::string stem_of(std::string_view path) {
  auto slash = path.rfind('/');
  auto name = slash == std::string_view::npos ? path : path.substr(slash + 1);
  auto dot = name.rfind('.');
  if (dot != std::string_view::npos && dot != 0) name = name.substr(0, dot);
  return std::string(name);
}

}  // namespace glossa
