// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers shared by the unit tests: temporary directories and the shared real-data folder.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "glossa/util/error.h"

namespace glossa::test {

// A fresh directory per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "glossa-test-XXXXXX").string();
    path_ = mkdtemp(tmpl.data());
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

// ../shared/data, or $GLOSSA_SHARED_DATA; empty if neither exists.
inline std::string shared_data() {
  if (const char* env = std::getenv("GLOSSA_SHARED_DATA")) return env;
  return std::filesystem::exists(GLOSSA_SHARED_DATA) ? GLOSSA_SHARED_DATA : "";
}

#define GLOSSA_REQUIRE_SHARED_DATA() \
  if (::glossa::test::shared_data().empty()) GTEST_SKIP() << "no ../shared/data here"

// Expects `stmt` to throw glossa::Error whose message contains `fragment`.
#define EXPECT_GLOSSA_ERROR(stmt, fragment)                                           \
  do {                                                                                \
    try {                                                                             \
      stmt;                                                                           \
      ADD_FAILURE() << "expected glossa::Error containing '" << (fragment) << "'";    \
    } catch (const ::glossa::Error& e) {                                              \
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what(); \
    }                                                                                 \
  } while (0)

}  // namespace glossa::test
