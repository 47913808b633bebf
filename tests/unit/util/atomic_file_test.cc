// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/util/atomic_file.h"

#include <sys/stat.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <iterator>

#include "../test_util.h"

namespace glossa {
namespace {

// A FIFO (as /dev/null, a device) is written in place: after the commit it is still a FIFO,
// and the reader at its other end got the bytes.
TEST(AtomicFile, WritesIntoAFifoWithoutReplacingIt) {
  const test::TempDir dir;
  const std::string fifo = dir.file("pipe");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto reader = std::async(std::launch::async, [&] {
    std::ifstream in(fifo, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  });
  write_file(fifo, "three bytes? no: more");
  EXPECT_EQ(reader.get(), "three bytes? no: more");
  struct stat st {};
  ASSERT_EQ(::stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.file("")), {}), 1);  // no temporary beside it
}

TEST(AtomicFile, ARegularFileIsReplacedWhole) {
  const test::TempDir dir;
  const std::string path = dir.file("out.txt");
  write_file(path, "first");
  write_file(path, "second");
  EXPECT_EQ(read_file(path), "second");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.file("")), {}), 1);
}

}  // namespace
}  // namespace glossa
