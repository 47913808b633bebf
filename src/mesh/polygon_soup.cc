// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/mesh/polygon_soup.h"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>

#include "glossa/io/text_lines.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::mesh {
namespace {

constexpr long long kMaxCount = 100000000;  // vertices or faces in one file

// OFF and OBJ: '#' starts a comment anywhere on a line.
constexpr io::LineSyntax kMeshText{'#', true};

double coordinate(std::string_view token, const std::string& name, long line) {
  const auto v = parse_double(token);
  if (!v || !std::isfinite(*v)) throw Error(name, at_line(line), "expected a finite coordinate, found '" + std::string(token) + "'");
  return *v;
}

}  // namespace

PolygonSoup parse_off(std::string_view text, const std::string& name) {
  io::TextLines lines(text, name, kMeshText);
  // The numbers of the file, line by line, after the optional header keyword.
  std::vector<std::pair<long, std::vector<std::string_view>>> rows;
  bool first = true;
  while (lines.next()) {
    auto tok = lines.fields();
    if (first) {
      first = false;
      const std::string_view head = tok.front();
      if (head.size() >= 3 && head.substr(head.size() - 3) == "OFF") {
        if (head != "OFF" && head != "COFF" && head != "NOFF" && head != "CNOFF")
          lines.fail("unsupported OFF variant '" + std::string(head) + "'");
        if (tok.size() > 1 && tok[1] == "BINARY") lines.fail("binary OFF is not supported");
        tok.erase(tok.begin());
        if (tok.empty()) continue;
      }
    }
    rows.emplace_back(lines.number(), std::move(tok));
  }
  if (rows.empty()) throw Error(name, "", "no OFF counts line");
  const auto& [count_line, counts] = rows.front();
  auto nv = counts.size() >= 2 ? parse_int(counts[0]) : std::nullopt;
  auto nf = counts.size() >= 2 ? parse_int(counts[1]) : std::nullopt;
  if (!nv || !nf || *nv < 0 || *nf < 0 || *nv > kMaxCount || *nf > kMaxCount)
    throw Error(name, at_line(count_line), "expected the counts 'vertices faces [edges]'");
  if (rows.size() < 1 + static_cast<std::size_t>(*nv + *nf))
    throw Error(name, "", "the file ends before its " + std::to_string(*nv) + " vertices and " + std::to_string(*nf) + " faces");
  PolygonSoup soup;
  soup.points.reserve(static_cast<std::size_t>(*nv));
  for (long long i = 0; i < *nv; ++i) {
    const auto& [line, tok] = rows[1 + i];
    if (tok.size() < 3) throw Error(name, at_line(line), "expected a vertex 'x y z'");
    soup.points.push_back({coordinate(tok[0], name, line), coordinate(tok[1], name, line), coordinate(tok[2], name, line)});
  }
  for (long long f = 0; f < *nf; ++f) {
    const auto& [line, tok] = rows[1 + *nv + f];
    auto n = parse_int(tok[0]);
    if (!n || *n < 1 || static_cast<std::size_t>(*n) + 1 > tok.size()) throw Error(name, at_line(line), "expected a face 'n i1 ... in'");
    std::vector<std::size_t> face;
    for (long long k = 1; k <= *n; ++k) {
      auto v = parse_int(tok[k]);
      if (!v || *v < 0 || *v >= *nv)
        throw Error(name, at_line(line), "face names vertex '" + std::string(tok[k]) + "' of " + std::to_string(*nv));
      face.push_back(static_cast<std::size_t>(*v));
    }
    soup.faces.push_back(std::move(face));
  }
  return soup;
}

PolygonSoup parse_obj(std::string_view text, const std::string& name) {
  io::TextLines lines(text, name, kMeshText);
  PolygonSoup soup;
  while (lines.next()) {
    const auto& tok = lines.fields();
    const long line = lines.number();
    if (tok[0] == "v") {
      if (tok.size() < 4) throw Error(name, at_line(line), "expected a vertex 'v x y z'");
      if (soup.points.size() >= kMaxCount) throw Error(name, at_line(line), "too many vertices");
      soup.points.push_back({coordinate(tok[1], name, line), coordinate(tok[2], name, line), coordinate(tok[3], name, line)});
    } else if (tok[0] == "f") {
      if (tok.size() < 2) throw Error(name, at_line(line), "expected a face 'f i j k'");
      std::vector<std::size_t> face;
      for (std::size_t k = 1; k < tok.size(); ++k) {
        const std::string_view ref = tok[k].substr(0, tok[k].find('/'));
        auto v = parse_int(ref);
        const auto n = static_cast<long long>(soup.points.size());
        if (v && *v < 0 && *v >= -n) *v += n + 1;  // relative: -1 is the last vertex so far
        if (!v || *v < 1 || *v > n)
          throw Error(name, at_line(line), "face names vertex '" + std::string(tok[k]) + "' of the " + std::to_string(n) + " so far");
        face.push_back(static_cast<std::size_t>(*v - 1));
      }
      soup.faces.push_back(std::move(face));
    }
  }
  return soup;
}

namespace {

// PLY's scalar types: size in bytes, and whether integer / signed.
struct PlyType {
  int size = 0;
  bool integer = true, is_signed = false;
};

std::optional<PlyType> ply_type(std::string_view t) {
  if (t == "char" || t == "int8") return PlyType{1, true, true};
  if (t == "uchar" || t == "uint8") return PlyType{1, true, false};
  if (t == "short" || t == "int16") return PlyType{2, true, true};
  if (t == "ushort" || t == "uint16") return PlyType{2, true, false};
  if (t == "int" || t == "int32") return PlyType{4, true, true};
  if (t == "uint" || t == "uint32") return PlyType{4, true, false};
  if (t == "float" || t == "float32") return PlyType{4, false, true};
  if (t == "double" || t == "float64") return PlyType{8, false, true};
  return std::nullopt;
}

struct PlyProperty {
  std::string name;
  bool list = false;
  PlyType count, value;  // count: lists only
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  enum class Format { ascii, little, big } format = Format::ascii;
  std::vector<PlyElement> elements;
  std::size_t body = 0;  // offset of the first byte after end_header's line
  long body_line = 0;
};

PlyHeader parse_ply_header(std::string_view bytes, const std::string& name) {
  io::TextLines lines(bytes, name);
  PlyHeader h;
  bool format = false;
  long last = 0;
  while (lines.next()) {
    const long line = lines.number();
    const auto& tok = lines.fields();
    if (line == 1) {
      if (tok.size() != 1 || tok[0] != "ply") lines.fail("a PLY file starts with the line 'ply'");
      last = line;
      continue;
    }
    auto bad = [&](const std::string& what) { return Error(name, at_line(line), what); };
    if (last == 0) throw Error(name, at_line(1), "a PLY file starts with the line 'ply'");
    if (line != last + 1) throw Error(name, at_line(last + 1), "empty line in the PLY header");
    last = line;
    const std::string_view key = tok[0];
    if (key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      if (format || tok.size() != 3 || tok[2] != "1.0" ||
          (tok[1] != "ascii" && tok[1] != "binary_little_endian" && tok[1] != "binary_big_endian"))
        throw bad("expected one 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      h.format = tok[1] == "ascii"                  ? PlyHeader::Format::ascii
                 : tok[1] == "binary_little_endian" ? PlyHeader::Format::little
                                                    : PlyHeader::Format::big;
      format = true;
    } else if (key == "element") {
      const auto count = tok.size() == 3 ? parse_int(tok[2]) : std::nullopt;
      if (!format || !count || *count < 0 || *count > kMaxCount) throw bad("expected 'element NAME COUNT' after the format line");
      h.elements.push_back({std::string(tok[1]), *count, {}});
    } else if (key == "property") {
      PlyProperty prop;
      if (tok.size() == 5 && tok[1] == "list") {
        const auto c = ply_type(tok[2]), v = ply_type(tok[3]);
        if (!c || !v || !c->integer) throw bad("expected 'property list COUNT_TYPE TYPE NAME' with an integer COUNT_TYPE");
        prop = {std::string(tok[4]), true, *c, *v};
      } else if (tok.size() == 3 && ply_type(tok[1])) {
        prop = {std::string(tok[2]), false, {}, *ply_type(tok[1])};
      } else {
        throw bad("expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME' with PLY's types");
      }
      if (h.elements.empty()) throw bad("a property before any element");
      h.elements.back().properties.push_back(std::move(prop));
    } else if (key == "end_header") {
      if (h.elements.empty()) throw bad("the PLY header declares no element");
      h.body = lines.line_end();
      h.body_line = line + 1;
      return h;
    } else {
      throw bad("unknown PLY header line '" + std::string(key) + "'");
    }
  }
  throw Error(name, "", "the PLY header has no end_header line");
}

// The body's values one at a time, as doubles (every PLY type fits one exactly), in ASCII or
// binary of either byte order.
class PlyBody {
 public:
  PlyBody(std::string_view bytes, const PlyHeader& h, const std::string& name)
      : bytes_(bytes), pos_(h.body), format_(h.format), name_(name), line_(h.body_line) {}

  double next(const PlyType& t, const std::string& what) {
    if (format_ == PlyHeader::Format::ascii) return next_text(t, what);
    if (bytes_.size() - pos_ < static_cast<std::size_t>(t.size))
      throw Error(name_, "byte " + std::to_string(pos_), "the file ends inside " + what);
    std::uint64_t u = 0;
    for (int i = 0; i < t.size; ++i) {
      const int shift = 8 * (format_ == PlyHeader::Format::little ? i : t.size - 1 - i);
      u |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[pos_ + static_cast<std::size_t>(i)])) << shift;
    }
    pos_ += static_cast<std::size_t>(t.size);
    if (!t.integer) {
      if (t.size == 4) {
        float f;
        const auto u32 = static_cast<std::uint32_t>(u);
        std::memcpy(&f, &u32, 4);
        return f;
      }
      double d;
      std::memcpy(&d, &u, 8);
      return d;
    }
    if (t.is_signed && (u >> (8 * t.size - 1)) & 1)
      return static_cast<double>(static_cast<std::int64_t>(u | (~std::uint64_t{0} << (8 * t.size))));
    return static_cast<double>(u);
  }

  // Bytes (binary) or tokens (ASCII) left, to bound what a count may claim.
  std::size_t left() const { return bytes_.size() - pos_; }
  std::string where() const { return format_ == PlyHeader::Format::ascii ? at_line(line_) : "byte " + std::to_string(pos_); }

 private:
  double next_text(const PlyType& t, const std::string& what) {
    while (pos_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[pos_]))) {
      if (bytes_[pos_] == '\n') ++line_;
      ++pos_;
    }
    std::size_t end = pos_;
    while (end < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[end]))) ++end;
    const std::string_view token = bytes_.substr(pos_, end - pos_);
    if (token.empty()) throw Error(name_, at_line(line_), "the file ends where " + what + " was expected");
    pos_ = end;
    if (t.integer) {
      const auto v = parse_int(token);
      const double lo = t.is_signed ? -std::ldexp(1.0, 8 * t.size - 1) : 0, hi = std::ldexp(1.0, 8 * t.size - (t.is_signed ? 1 : 0)) - 1;
      if (!v || static_cast<double>(*v) < lo || static_cast<double>(*v) > hi)
        throw Error(name_, at_line(line_), "expected " + what + " (an integer of its type), found '" + std::string(token) + "'");
      return static_cast<double>(*v);
    }
    const auto v = parse_double(token);
    if (!v) throw Error(name_, at_line(line_), "expected " + what + ", found '" + std::string(token) + "'");
    return *v;
  }

  std::string_view bytes_;
  std::size_t pos_;
  PlyHeader::Format format_;
  const std::string& name_;
  long line_;
};

}  // namespace

PolygonSoup parse_ply(std::string_view bytes, const std::string& name) {
  const PlyHeader h = parse_ply_header(bytes, name);
  PlyBody body(bytes, h, name);
  PolygonSoup soup;
  bool have_vertices = false;
  for (const PlyElement& e : h.elements) {
    const bool vertex = e.name == "vertex", face = e.name == "face";
    int xyz[3] = {-1, -1, -1}, indices = -1;
    for (std::size_t i = 0; i < e.properties.size(); ++i) {
      const PlyProperty& p = e.properties[i];
      if (vertex && !p.list && (p.name == "x" || p.name == "y" || p.name == "z")) xyz[p.name[0] - 'x'] = static_cast<int>(i);
      if (face && p.list && (p.name == "vertex_indices" || p.name == "vertex_index")) {
        if (!p.value.integer) throw Error(name, "element face", "'" + p.name + "' must be a list of integers");
        indices = static_cast<int>(i);
      }
    }
    if (vertex && (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0)) throw Error(name, "element vertex", "needs the properties x, y and z");
    if (face && indices < 0) throw Error(name, "element face", "needs the property list vertex_indices");
    if (face && !have_vertices) throw Error(name, "element face", "comes before the vertices it names");
    // Every entry takes at least a byte (binary) or a character: a count beyond what is left is a lie.
    if (static_cast<std::size_t>(e.count) > body.left())
      throw Error(name, "element " + e.name, std::to_string(e.count) + " entries announced, more than the file holds");
    if (vertex) soup.points.reserve(static_cast<std::size_t>(e.count));
    if (face) soup.faces.reserve(static_cast<std::size_t>(e.count));
    for (long long n = 0; n < e.count; ++n) {
      const std::string what_entry = e.name + " " + std::to_string(n);
      std::array<double, 3> point{};
      std::vector<std::size_t> f;
      for (std::size_t i = 0; i < e.properties.size(); ++i) {
        const PlyProperty& p = e.properties[i];
        if (!p.list) {
          const double v = body.next(p.value, "property " + p.name + " of " + what_entry);
          for (int c = 0; c < 3; ++c)
            if (vertex && xyz[c] == static_cast<int>(i)) {
              if (!std::isfinite(v))
                throw Error(name, body.where(), "vertex " + std::to_string(n) + " has a coordinate that is not finite");
              point[c] = v;
            }
          continue;
        }
        const double count = body.next(p.count, "the length of list " + p.name + " of " + what_entry);
        if (count < 0)
          throw Error(name, body.where(),
                      "list " + p.name + " of " + what_entry + " has length " + std::to_string(static_cast<long long>(count)));
        if (count > static_cast<double>(body.left()))
          throw Error(name, body.where(),
                      "list " + p.name + " of " + what_entry + " announces " + std::to_string(static_cast<long long>(count)) +
                          " items, more than the file holds");
        for (long long k = 0; k < static_cast<long long>(count); ++k) {
          const double v = body.next(p.value, "an item of list " + p.name + " of " + what_entry);
          if (face && indices == static_cast<int>(i)) {
            if (v < 0 || v >= static_cast<double>(soup.points.size()))
              throw Error(
                  name, body.where(),
                  what_entry + " names vertex " + std::to_string(static_cast<long long>(v)) + " of " + std::to_string(soup.points.size()));
            f.push_back(static_cast<std::size_t>(v));
          }
        }
      }
      if (vertex) soup.points.push_back(point);
      if (face) soup.faces.push_back(std::move(f));
    }
    if (vertex) have_vertices = true;
  }
  if (!have_vertices) throw Error(name, "", "no vertex element");
  return soup;
}

}  // namespace glossa::mesh
