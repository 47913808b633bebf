// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/io/htk_param.h"

#include <fstream>

#include "../test_util.h"
#include "glossa/io/param_kind.h"

namespace glossa::io {
namespace {

ParamFile sample(ParamKind kind, int dim, int frames) {
  ParamFile p;
  p.kind = kind;
  p.dim = dim;
  p.sample_period = 50000;
  for (int i = 0; i < dim * frames; ++i)
    p.data.push_back(kind.stored_as_shorts() ? static_cast<float>(i * 7 - 20) : 0.25f * static_cast<float>(i) - 3.0f);
  return p;
}

TEST(ParamKind, ParsesAndPrintsInHtkOrder) {
  EXPECT_EQ(ParamKind::parse("USER_D_A").code, 9 | 0400 | 01000);
  EXPECT_EQ(ParamKind::parse("MFCC_0_D_A_Z").to_string(), "MFCC_D_A_Z_0");
  EXPECT_EQ(ParamKind::parse("USER_E_D_N_A_K").code, 9 | 0100 | 0400 | 0200 | 01000 | 010000);
  EXPECT_GLOSSA_ERROR(ParamKind::parse("USER_Q"), "unknown qualifier _Q");
  EXPECT_GLOSSA_ERROR(ParamKind::parse("FOO_D"), "unknown base kind FOO");
}

TEST(HtkParam, HeaderIsBigEndianByDefault) {
  std::string b = encode_param_file(sample(ParamKind::parse("USER_D_A"), 18, 2));
  ASSERT_EQ(b.size(), 12u + 2 * 72);
  const unsigned char* p = reinterpret_cast<const unsigned char*>(b.data());
  EXPECT_EQ(p[3], 2);  // nSamples = 2, big-endian
  EXPECT_EQ((p[4] << 24) | (p[5] << 16) | (p[6] << 8) | p[7], 50000);
  EXPECT_EQ((p[8] << 8) | p[9], 72);  // sampSize
  EXPECT_EQ((p[10] << 8) | p[11], 9 | 0400 | 01000);
}

struct RoundTripCase {
  const char* kind;
  int dim;
  ByteOrder order;
  bool crc;
};

class RoundTrip : public ::testing::TestWithParam<RoundTripCase> {};

TEST_P(RoundTrip, ReadsBackWhatItWrote) {
  const auto& c = GetParam();
  test::TempDir dir;
  ParamFile p = sample(ParamKind::parse(c.kind), c.dim, 7);
  write_param_file(dir.file("x.htk"), p, {c.order, c.crc});
  ParamFile q = read_param_file(dir.file("x.htk"), {c.order});
  EXPECT_EQ(q.kind, p.kind) << q.kind.to_string();
  EXPECT_EQ(q.dim, p.dim);
  EXPECT_EQ(q.sample_period, p.sample_period);
  EXPECT_EQ(q.data, p.data);
}

INSTANTIATE_TEST_SUITE_P(
    EveryQualifierBothOrders, RoundTrip,
    ::testing::Values(RoundTripCase{"USER", 6, ByteOrder::big, false}, RoundTripCase{"USER", 6, ByteOrder::little, false},
                      RoundTripCase{"USER_D_A", 18, ByteOrder::big, false}, RoundTripCase{"USER_D_A", 18, ByteOrder::little, true},
                      RoundTripCase{"USER_E", 7, ByteOrder::big, false}, RoundTripCase{"USER_E_D_N", 13, ByteOrder::little, false},
                      RoundTripCase{"USER_D_Z", 12, ByteOrder::big, false}, RoundTripCase{"USER_0_D_A", 21, ByteOrder::big, true},
                      RoundTripCase{"MFCC_E_D_A_Z", 39, ByteOrder::little, true}, RoundTripCase{"USER_D_A", 18, ByteOrder::big, true},
                      RoundTripCase{"WAVEFORM", 1, ByteOrder::big, true}),
    [](const ::testing::TestParamInfo<RoundTripCase>& test) {
      std::string n =
          std::string(test.param.kind) + (test.param.order == ByteOrder::big ? "_big" : "_little") + (test.param.crc ? "_crc" : "");
      for (char& ch : n)
        if (ch == '0') ch = 'z';
      return n;
    });

TEST(HtkParam, CrcDetectsACorruptedValue) {
  std::string b = encode_param_file(sample(ParamKind::parse("USER_D_A"), 18, 3), {ByteOrder::big, true});
  EXPECT_NO_THROW(decode_param_file(b, "ok.htk"));
  b[40] ^= 0x01;
  EXPECT_GLOSSA_ERROR(decode_param_file(b, "bad.htk"), "CRC mismatch");
}

TEST(HtkParam, CrcMatchesHtkDefinition) {
  // (crc*65536 + u16) mod 36897 over big-endian units: units 0x0001, 0x0002 -> (1*65536+2) % 36897.
  const char data[] = {0x00, 0x01, 0x00, 0x02};
  EXPECT_EQ(htk_crcc(std::string_view(data, 4), ByteOrder::big), (65536 + 2) % 36897);
}

TEST(HtkParam, TruncatedFileNamesFileAndOffset) {
  std::string b = encode_param_file(sample(ParamKind::parse("USER"), 6, 4));
  b.resize(b.size() - 5);
  EXPECT_GLOSSA_ERROR(decode_param_file(b, "t.htk"), "t.htk: byte 103: header promises 4 frames");
  EXPECT_GLOSSA_ERROR(decode_param_file(b, "t.htk"), "truncated");
  EXPECT_GLOSSA_ERROR(decode_param_file(b.substr(0, 7), "t.htk"), "inside the 12-byte HTK header");
  EXPECT_GLOSSA_ERROR(decode_param_file("", "e.htk"), "e.htk: byte 0: empty file");
}

TEST(HtkParam, WrongByteOrderIsNamed) {
  std::string b = encode_param_file(sample(ParamKind::parse("USER_D_A"), 18, 5), {ByteOrder::little, false});
  EXPECT_GLOSSA_ERROR(decode_param_file(b, "n.htk"), "does when read little-endian");
}

TEST(HtkParam, SampSizeMustFitTheKind) {
  std::string b = encode_param_file(sample(ParamKind::parse("USER"), 17, 2));
  b[10] = 0x03;  // kind := USER_D_A (0x0309)
  b[11] = 0x09;
  EXPECT_GLOSSA_ERROR(decode_param_file(b, "k.htk"), "byte 8: sampSize gives 17 values per frame");
  std::string c = encode_param_file(sample(ParamKind::parse("USER"), 3, 4));
  c[9] = 6;  // sampSize 6: not whole floats; 4 frames * 6 != size either, so fix nSamples
  c[3] = 8;
  EXPECT_GLOSSA_ERROR(decode_param_file(c, "s.htk"), "sampSize 6 is not a multiple of 4");
}

TEST(HtkParam, ReadsCompressedFiles) {
  // Hand-built USER_C file: dim 2, A = (2, 4), B = (1, 0), 3 frames.
  std::string b;
  auto put32 = [&](std::uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) b += static_cast<char>(v >> s);
  };
  auto put16 = [&](std::uint16_t v) {
    b += static_cast<char>(v >> 8);
    b += static_cast<char>(v);
  };
  auto putf = [&](float f) { put32(std::bit_cast<std::uint32_t>(f)); };
  put32(3 + 4);  // nSamples counts A and B as 4 samples
  put32(100000);
  put16(4);          // sampSize: 2 shorts
  put16(9 | 02000);  // USER_C
  putf(2);
  putf(4);
  putf(1);
  putf(0);
  const std::int16_t x[] = {1, 8, -3, 4, 0, -2};
  for (auto v : x) put16(static_cast<std::uint16_t>(v));
  ParamFile p = decode_param_file(b, "c.htk");
  EXPECT_EQ(p.kind.to_string(), "USER");
  ASSERT_EQ(p.frames(), 3u);
  const float want[] = {1.0f, 2.0f, -1.0f, 1.0f, 0.5f, -0.5f};  // (x + B) / A
  for (int i = 0; i < 6; ++i) EXPECT_FLOAT_EQ(p.data[i], want[i]);
}

TEST(HtkParam, NonFiniteValuesAreRejected) {
  ParamFile p = sample(ParamKind::parse("USER"), 2, 2);
  std::string b = encode_param_file(p);
  b[12] = 0x7f;
  b[13] = static_cast<char>(0xc0);
  b[14] = 0;
  b[15] = 0;  // NaN
  EXPECT_GLOSSA_ERROR(decode_param_file(b, "nan.htk"), "byte 12: value is not a finite number");
}

TEST(HtkParam, FailedWriteLeavesNoFile) {
  test::TempDir dir;
  ParamFile p = sample(ParamKind::parse("USER_D_A"), 17, 2);  // 17 does not split into 3 blocks
  EXPECT_THROW(write_param_file(dir.file("bad.htk"), p), Error);
  EXPECT_FALSE(std::filesystem::exists(dir.file("bad.htk")));
  for (auto& e : std::filesystem::directory_iterator(dir.file(""))) ADD_FAILURE() << "left behind: " << e.path();
}

}  // namespace
}  // namespace glossa::io
