// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/io/raw_float.h"

#include <cmath>
#include <limits>

#include "../test_util.h"
#include "glossa/util/zeroed_buffer.h"

namespace glossa::io {
namespace {

TEST(RawFloats, MappedFileHoldsWhatIsRead) {
  test::TempDir dir;
  std::vector<float> v;
  for (int i = 0; i < 3000; ++i) v.push_back(static_cast<float>(std::sin(i)));
  write_raw_floats(dir.file("a.f32"), v);
  const MappedRawFloats m(dir.file("a.f32"), 6);
  ASSERT_EQ(m.size(), v.size());
  EXPECT_EQ(std::vector<float>(m.data(), m.data() + m.size()), read_raw_floats(dir.file("a.f32"), 6));
  write_raw_floats(dir.file("empty.f32"), {});
  EXPECT_EQ(MappedRawFloats(dir.file("empty.f32"), 6).size(), 0u);
}

TEST(RawFloats, MappedFileIsCheckedAsARead) {
  test::TempDir dir;
  write_raw_floats(dir.file("odd.f32"), std::vector<float>(7, 1.0f));
  EXPECT_GLOSSA_ERROR(MappedRawFloats(dir.file("odd.f32"), 6), "byte 24: stream of 28 bytes is not a whole number of 6-float frames");
  std::vector<float> v(12, 1.0f);
  v[8] = std::numeric_limits<float>::infinity();
  write_raw_floats(dir.file("inf.f32"), v);
  EXPECT_GLOSSA_ERROR(MappedRawFloats(dir.file("inf.f32"), 6), "byte 32: value is not a finite number (frame 1)");
  v[8] = std::numeric_limits<float>::quiet_NaN();
  write_raw_floats(dir.file("nan.f32"), v);
  EXPECT_GLOSSA_ERROR(read_raw_floats(dir.file("nan.f32"), 6), "byte 32: value is not a finite number (frame 1)");
  EXPECT_GLOSSA_ERROR(MappedRawFloats(dir.file("missing.f32"), 6), "cannot open");
}

TEST(ZeroedBuffer, LargeAndSmallComeZeroedAndWritable) {
  for (std::size_t bytes : {std::size_t{8}, std::size_t{5} << 20}) {
    const ZeroedBuffer b(bytes);
    double* d = b.as<double>();
    double sum = 0;
    for (std::size_t i = 0; i < bytes / sizeof(double); ++i) sum += d[i];
    EXPECT_EQ(sum, 0.0);
    d[bytes / sizeof(double) - 1] = 1.0;
    EXPECT_EQ(d[bytes / sizeof(double) - 1], 1.0);
  }
}

}  // namespace
}  // namespace glossa::io
