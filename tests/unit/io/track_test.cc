// SPDX-License-Identifier: GPL-3.0-or-later
#include <cmath>
#include <cstring>

#include "../test_util.h"
#include "glossa/io/est_track.h"
#include "glossa/io/mview_track.h"
#include "glossa/io/table_track.h"
#include "glossa/io/track_format.h"
#include "glossa/io/txy_track.h"

namespace glossa::io {
namespace {

TEST(EstTrack, AsciiWithHeader) {
  Track t = parse_est_track(
      "EST_File Track\nDataType ascii\nNumFrames 3\nNumChannels 2\nChannel_0 tt_x\nChannel_1 tt_y\n"
      "EST_Header_End\n0.000 1 1.5 2.5\n0.002 0 9 9\n0.004 1 3.5 4.5\n",
      "a.ema");
  EXPECT_EQ(t.names, (std::vector<std::string>{"tt_x", "tt_y"}));
  EXPECT_NEAR(t.rate, 500.0, 1e-9);
  ASSERT_EQ(t.frames(), 3u);
  EXPECT_TRUE(std::isnan(t.at(1, 0)));  // break flag 0: no data
  EXPECT_EQ(t.at(2, 1), 4.5);
}

TEST(EstTrack, BinaryBothOrders) {
  for (const char* order : {"01", "10"}) {
    std::string s = std::string("EST_File Track\nDataType binary\nByteOrder ") + order +
                    "\nNumFrames 2\nNumChannels 1\nChannel_0 T1_py\nEST_Header_End\n";
    const float v[] = {0.0f, 1.0f, 7.0f, 0.01f, 1.0f, 8.0f};
    for (float f : v) {
      unsigned char b[4];
      std::memcpy(b, &f, 4);
      if (std::string(order) == "10") std::swap(b[0], b[3]), std::swap(b[1], b[2]);
      s.append(reinterpret_cast<char*>(b), 4);
    }
    Track t = parse_est_track(s, "b.ema");
    EXPECT_EQ(t.names[0], "T1_py");
    EXPECT_NEAR(t.rate, 100.0, 1e-3);
    EXPECT_EQ(t.at(1, 0), 8.0);
    EXPECT_GLOSSA_ERROR(parse_est_track(s.substr(0, s.size() - 3), "b.ema"), "binary data has");
  }
}

TEST(EstTrack, AbsurdHeaderCountsAreRejectedBeforeAllocating) {
  EXPECT_GLOSSA_ERROR(parse_est_track("EST_File Track\nDataType binary\nNumFrames 4000000000000000000\n"
                                      "NumChannels 3000000000\nEST_Header_End\n",
                                      "huge.ema"),
                      "cannot fit a file of");
}

TEST(EstTrack, HeaderlessRowsAndErrors) {
  Track t = parse_est_track("0.000 1 1 2 3\n0.010 1 4 5 6\n", "m.ema");
  EXPECT_EQ(t.names, (std::vector<std::string>{"0", "1", "2"}));
  EXPECT_GLOSSA_ERROR(parse_est_track("0 1 1 2\n0.01 1 x 2\n", "m.ema"), "m.ema: line 2, column 3: expected a number");
  EXPECT_GLOSSA_ERROR(parse_est_track("0 1 1 2\n0.01 1 2\n", "m.ema"), "line 2: expected 4 fields");
  EXPECT_GLOSSA_ERROR(parse_est_track("", "e.ema"), "empty file");
}

TEST(TxyTrack, MicrobeamRowsWithMissingValues) {
  std::string row0 = "0", row1 = "6866";
  for (int i = 0; i < 16; ++i) {
    row0 += "\t1000000";
    row1 += "\t" + std::to_string(1000 * (i + 1));
  }
  Track t = parse_txy_track(row0 + "\r\n" + row1 + "\r\n", "x.txy");
  EXPECT_NEAR(t.rate, 1e6 / 6866, 1e-9);
  EXPECT_TRUE(std::isnan(t.at(0, 4)));
  EXPECT_EQ(t.names[4], "T1_x");
  EXPECT_EQ(t.at(1, *t.find("T1_y")), 6000.0);
  EXPECT_GLOSSA_ERROR(parse_txy_track("0 1 2\n", "x.txy"), "x.txy: line 1: expected 17 fields");
}

TEST(TableTrack, NamedColumnsCommentsAndNaN) {
  Track t = parse_table_track("# comment\ntime_s\tTT_x\tTT_z\n0.00\t1\t2\n0.01\tnan\t3\n0.02\t5\t6\n", "h.tsv");
  EXPECT_EQ(t.names, (std::vector<std::string>{"TT_x", "TT_z"}));
  EXPECT_NEAR(t.rate, 100.0, 1e-9);
  EXPECT_TRUE(std::isnan(t.at(1, 0)));
  EXPECT_GLOSSA_ERROR(parse_table_track("t,a\n0,1\n0.1,abc\n", "c.csv"),
                      "c.csv: line 3, column 2: expected a number in column 'a', found 'abc'");
  EXPECT_GLOSSA_ERROR(parse_table_track("a,b\n1,2\n", "c.csv"), "no time column");
  EXPECT_EQ(parse_table_track("a,b\n1,2\n3,4\n", "c.csv", 0, 250.0).rate, 250.0);
  EXPECT_GLOSSA_ERROR(parse_table_track("t,a\n0,1\n0.1,2,3\n", "c.csv"), "line 3: expected 2 cells");
}

TEST(TrackFormat, FromExtensionAndName) {
  EXPECT_EQ(track_format_from_path("a/b.ema"), TrackFormat::est);
  EXPECT_EQ(track_format_from_path("b.TXY"), TrackFormat::txy);
  EXPECT_EQ(track_format_from_path("b.mat"), TrackFormat::mat);
  EXPECT_GLOSSA_ERROR(track_format_from_path("b.xyz"), "use --format");
  EXPECT_EQ(track_format_from_name("RAW"), TrackFormat::raw);
}

TEST(MviewTrack, RealHaskinsFileMatchesItsTsvExport) {
  GLOSSA_REQUIRE_SHARED_DATA();
  const std::string dir = test::shared_data() + "/ema/haskins/";
  Track m = read_mview_track(dir + "F01_B01_S01_R01_N.mat");
  Track t = read_table_track(dir + "F01_B01_S01_R01_N.tsv");
  EXPECT_EQ(m.rate, 100.0);
  ASSERT_EQ(m.frames(), t.frames());
  for (const char* ch : {"TT_x", "TT_z", "TB_x", "TB_z", "TR_x", "TR_z"}) {
    auto a = m.find(ch), b = t.find(ch);
    ASSERT_TRUE(a && b) << ch;
    double worst = 0;
    for (std::size_t f = 0; f < m.frames(); ++f) worst = std::max(worst, std::abs(m.at(f, *a) - t.at(f, *b)));
    EXPECT_LT(worst, 1e-3) << ch;  // the TSV keeps 4 decimals
  }
  EXPECT_GLOSSA_ERROR(read_mview_track(dir + "F01_B01_S01_R01_N.tsv"), "not a MATLAB 5 MAT-file");
}

}  // namespace
}  // namespace glossa::io
