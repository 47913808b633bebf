// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/mesh/polygon_soup.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "../test_util.h"
#include "glossa/mesh/surface_mesh.h"
#include "glossa/util/atomic_file.h"

namespace glossa::mesh {
namespace {

// A tetrahedron as PLY: ASCII, and binary in both byte orders with the same numbers, with an
// extra vertex property and an extra element to read past.
const char* const kHeader =
    "ply\nformat %s 1.0\ncomment a tetrahedron\nelement vertex 4\nproperty float x\nproperty double y\n"
    "property uchar flag\nproperty float z\nelement face 4\nproperty list uchar int vertex_indices\n"
    "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n";
const double kPoints[4][3] = {{0, 0, 0}, {1.5, 0, 0}, {0, 2.25, 0}, {0, 0, -3}};
const int kFaces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

std::string header(const char* format) {
  char buf[512];
  std::snprintf(buf, sizeof buf, kHeader, format);
  return buf;
}

template <typename T>
void put(std::string& out, T v, bool big) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big) std::reverse(b, b + sizeof(T));  // the test machine is little-endian (x86-64)
  out.append(b, sizeof(T));
}

std::string binary(bool big) {
  std::string s = header(big ? "binary_big_endian" : "binary_little_endian");
  for (const auto& p : kPoints) {
    put(s, static_cast<float>(p[0]), big);
    put(s, p[1], big);
    put(s, static_cast<unsigned char>(7), big);
    put(s, static_cast<float>(p[2]), big);
  }
  for (const auto& f : kFaces) {
    put(s, static_cast<unsigned char>(3), big);
    for (int i : f) put(s, static_cast<std::int32_t>(i), big);
  }
  put(s, std::int32_t{0}, big);
  put(s, std::int32_t{1}, big);
  return s;
}

std::string ascii() {
  std::string s = header("ascii");
  for (const auto& p : kPoints) s += std::to_string(p[0]) + " " + std::to_string(p[1]) + " 7 " + std::to_string(p[2]) + "\n";
  for (const auto& f : kFaces) s += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n";
  return s + "0 1\n";
}

void expect_tetrahedron(const PolygonSoup& s) {
  ASSERT_EQ(s.points.size(), 4u);
  ASSERT_EQ(s.faces.size(), 4u);
  for (int i = 0; i < 4; ++i)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(s.points[i][c], kPoints[i][c]);
  for (int f = 0; f < 4; ++f)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(s.faces[f][c], static_cast<std::size_t>(kFaces[f][c]));
}

TEST(Ply, AsciiAndBothByteOrdersReadTheSame) {
  expect_tetrahedron(parse_ply(ascii(), "a.ply"));
  expect_tetrahedron(parse_ply(binary(false), "le.ply"));
  expect_tetrahedron(parse_ply(binary(true), "be.ply"));
}

TEST(Ply, WhatCgalWritesReadsBack) {
  test::TempDir dir;
  write_file(dir.file("t.ply"), binary(false));
  const Mesh m = read_mesh(dir.file("t.ply"));
  write_mesh(dir.file("again.ply"), m);
  const MeshArrays a = to_arrays(m), b = to_arrays(read_mesh(dir.file("again.ply")));
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.faces, b.faces);
}

TEST(Ply, BadFilesGiveTheirPlace) {
  std::string neg = binary(false);
  neg[neg.find("end_header\n") + 11 + 4 * (4 + 8 + 1 + 4)] = static_cast<char>(0xff);  // first face: 255 items
  EXPECT_GLOSSA_ERROR(parse_ply(neg, "n.ply"), "announces 255 items, more than the file holds");
  std::string s = header("binary_little_endian");
  s.replace(s.find("list uchar int"), 14, "list short int");
  std::string body;
  for (const auto& p : kPoints) {
    put(body, static_cast<float>(p[0]), false);
    put(body, p[1], false);
    put(body, static_cast<unsigned char>(7), false);
    put(body, static_cast<float>(p[2]), false);
  }
  put(body, std::int16_t{-1}, false);
  body += std::string(64, '\0');
  EXPECT_GLOSSA_ERROR(parse_ply(s + body, "s.ply"), "list vertex_indices of face 0 has length -1");
  std::string big = ascii();
  big.replace(big.find("vertex 4"), 8, "vertex 99999999");
  EXPECT_GLOSSA_ERROR(parse_ply(big, "b.ply"), "b.ply: element vertex: 99999999 entries announced, more than the file holds");
  std::string out_of_range = ascii();
  out_of_range.replace(out_of_range.find("3 0 2 1"), 7, "3 0 2 9");
  EXPECT_GLOSSA_ERROR(parse_ply(out_of_range, "r.ply"), "face 0 names vertex 9 of 4");
  EXPECT_GLOSSA_ERROR(parse_ply("ply\nproperty float x\n", "p.ply"), "p.ply: line 2: a property before any element");
  EXPECT_GLOSSA_ERROR(parse_ply("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n1\n", "x.ply"),
                      "needs the properties x, y and z");
  EXPECT_GLOSSA_ERROR(parse_ply(ascii().substr(0, ascii().size() - 3), "short.ply"),
                      "short.ply: line 23: the file ends where property vertex2 of edge 0");
}

}  // namespace
}  // namespace glossa::mesh
