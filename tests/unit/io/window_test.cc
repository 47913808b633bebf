// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/io/window.h"

#include "../test_util.h"

namespace glossa::io {
namespace {

TEST(Window, ReadsHtsWindowFiles) {
  Window w = parse_window("3 -0.5 0.0 0.5\n", "win2");
  EXPECT_EQ(w.coef, (std::vector<double>{-0.5, 0.0, 0.5}));
  EXPECT_EQ(w.half(), 1);
  EXPECT_EQ(parse_window("1\n1.0\n", "win1").coef, std::vector<double>{1.0});
}

TEST(Window, RoundTrips) {
  test::TempDir dir;
  for (const Window& w : default_windows()) {
    write_window(dir.file("w"), w);
    EXPECT_EQ(read_window(dir.file("w")), w);
  }
}

TEST(Window, Errors) {
  EXPECT_GLOSSA_ERROR(parse_window("", "w"), "w: line 1: empty window file");
  EXPECT_GLOSSA_ERROR(parse_window("2 0.5 0.5", "w"), "odd number of coefficients");
  EXPECT_GLOSSA_ERROR(parse_window("3 1 2", "w"), "declares 3 coefficients but has 2");
  EXPECT_GLOSSA_ERROR(parse_window("3 1\n2 x", "w"), "w: line 2: expected a number, found 'x'");
}

}  // namespace
}  // namespace glossa::io
