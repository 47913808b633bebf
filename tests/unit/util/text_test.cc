// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/util/text.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

namespace glossa {
namespace {

// What parse_double must give: from_chars' value, bit for bit, or nothing.
std::optional<double> reference(std::string_view t) {
  if (t.empty()) return std::nullopt;
  if (t.front() == '+') t.remove_prefix(1);
  double v = 0;
  auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || p != t.data() + t.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

void expect_same(const std::string& t) {
  const auto got = parse_double(t), want = reference(t);
  ASSERT_EQ(got.has_value(), want.has_value()) << "'" << t << "'";
  if (got) {
    std::uint64_t a, b;
    std::memcpy(&a, &*got, 8);
    std::memcpy(&b, &*want, 8);
    ASSERT_EQ(a, b) << "'" << t << "': " << *got << " against " << *want;
  }
}

TEST(ParseDouble, GivesFromCharsValueForEveryWayNumbersAreWritten) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-10, 10);
  std::uniform_int_distribution<int> exponent(-40, 40), precision(0, 18);
  const char* formats[] = {"%.*e", "%.*g", "%.*f", "%.*E"};
  char buf[512];
  for (int n = 0; n < 400000; ++n) {
    const double v = mantissa(rng) * std::pow(10.0, exponent(rng));
    std::snprintf(buf, sizeof buf, formats[n % 4], precision(rng), v);
    expect_same(buf);
  }
  // the shortest round trip, as glossa writes MMFs
  for (int n = 0; n < 100000; ++n) {
    const double v = mantissa(rng) * std::pow(10.0, exponent(rng));
    auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
    expect_same(std::string(buf, r.ptr));
  }
}

TEST(ParseDouble, EdgesAndNonNumbers) {
  for (const char* t : {"0",
                        "-0",
                        "+0",
                        "0.0",
                        "-0e5",
                        "0e999",
                        "1e22",
                        "1e23",
                        "1e-22",
                        "1e-23",
                        "123456789012345",
                        "1234567890123456",
                        "0.000000000000000000000000001",
                        "9007199254740993",
                        "1.",
                        ".5",
                        "-.5",
                        "1e",
                        "1e+",
                        "e5",
                        "-",
                        "+",
                        "",
                        " 1",
                        "1 ",
                        "1x",
                        "inf",
                        "-inf",
                        "nan",
                        "1e400",
                        "-1e400",
                        "1e-400",
                        "00012",
                        "1.5e+01",
                        "1.5E-01",
                        "+-5",
                        "--5",
                        "1e0001",
                        "1e00001",
                        "2.2250738585072014e-308",
                        "4.9406564584124654e-324",
                        "1.7976931348623157e+308",
                        "0x10"})
    expect_same(t);
}

void expect_shortest(double v) {
  char want[64], got[64];
  const auto w = std::to_chars(want, want + sizeof want, v, std::chars_format::scientific).ptr;
  const auto g = to_chars_scientific(got, got + sizeof got, v);
  ASSERT_EQ(std::string(got, g), std::string(want, w)) << "bits of " << want;
}

TEST(ToCharsScientific, GivesToCharsBytesForEveryKindOfNumber) {
  std::mt19937_64 rng(11);
  // any double at all (most need 16 or 17 digits)
  for (int n = 0; n < 300000; ++n) {
    std::uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, 8);
    if (std::isfinite(v)) expect_shortest(v);
  }
  // numbers of few digits (HTK's 7, and every length up to 17), across the fast path's range
  std::uniform_real_distribution<double> mantissa(1, 10);
  std::uniform_int_distribution<int> exponent(-12, 40), digits(1, 17);
  char buf[64];
  for (int n = 0; n < 400000; ++n) {
    std::snprintf(buf, sizeof buf, "%.*e", digits(rng) - 1, (n % 2 ? -1 : 1) * mantissa(rng) * std::pow(10.0, exponent(rng)));
    expect_shortest(std::strtod(buf, nullptr));
  }
  // the results of arithmetic, as re-estimation makes them
  for (int n = 1; n < 100000; ++n) expect_shortest(static_cast<double>(n) / 7.0 * 1e-3);
  for (double v : {0.0,
                   -0.0,
                   1.0,
                   -1.0,
                   10.0,
                   0.1,
                   1e-8,
                   9.99999999999999e-9,
                   1e36,
                   9.99999999999999e35,
                   1e22,
                   1e23,
                   123456789012345.0,
                   1234567890123456.0,
                   0.3,
                   0.30000000000000004,
                   2.5e-7,
                   5e-324,
                   1.7976931348623157e308,
                   999999999999999.9,
                   9.999999999999999e14,
                   1e15,
                   1e14})
    expect_shortest(v);
}

}  // namespace
}  // namespace glossa
