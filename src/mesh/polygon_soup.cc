#include "glossa/mesh/polygon_soup.h"

#include <cmath>
#include <set>

#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::mesh {
namespace {

constexpr long long kMaxCount = 100000000;  // vertices or faces in one file

std::string_view strip_comment(std::string_view line) {
  const auto hash = line.find('#');
  return hash == std::string_view::npos ? line : line.substr(0, hash);
}

double coordinate(std::string_view token, const std::string& name, long line) {
  const auto v = parse_double(token);
  if (!v || !std::isfinite(*v))
    throw Error(name, at_line(line), "expected a finite coordinate, found '" + std::string(token) + "'");
  return *v;
}

}  // namespace

PolygonSoup parse_off(std::string_view text, const std::string& name) {
  LineReader lines(text);
  std::string_view raw;
  // The numbers of the file, line by line, after the optional header keyword.
  std::vector<std::pair<long, std::vector<std::string_view>>> rows;
  bool first = true;
  while (lines.next(raw)) {
    auto tok = split_blanks(strip_comment(raw));
    if (tok.empty()) continue;
    if (first) {
      first = false;
      const std::string_view head = tok.front();
      if (head.size() >= 3 && head.substr(head.size() - 3) == "OFF") {
        if (head != "OFF" && head != "COFF" && head != "NOFF" && head != "CNOFF")
          throw Error(name, at_line(lines.number()), "unsupported OFF variant '" + std::string(head) + "'");
        if (tok.size() > 1 && tok[1] == "BINARY") throw Error(name, at_line(lines.number()), "binary OFF is not supported");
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
    const auto& [line, tok] = rows[static_cast<std::size_t>(1 + i)];
    if (tok.size() < 3) throw Error(name, at_line(line), "expected a vertex 'x y z'");
    soup.points.push_back({coordinate(tok[0], name, line), coordinate(tok[1], name, line), coordinate(tok[2], name, line)});
  }
  for (long long f = 0; f < *nf; ++f) {
    const auto& [line, tok] = rows[static_cast<std::size_t>(1 + *nv + f)];
    auto n = parse_int(tok[0]);
    if (!n || *n < 1 || static_cast<std::size_t>(*n) + 1 > tok.size())
      throw Error(name, at_line(line), "expected a face 'n i1 ... in'");
    std::vector<std::size_t> face;
    for (long long k = 1; k <= *n; ++k) {
      auto v = parse_int(tok[static_cast<std::size_t>(k)]);
      if (!v || *v < 0 || *v >= *nv)
        throw Error(name, at_line(line), "face names vertex '" + std::string(tok[static_cast<std::size_t>(k)]) + "' of " + std::to_string(*nv));
      face.push_back(static_cast<std::size_t>(*v));
    }
    soup.faces.push_back(std::move(face));
  }
  return soup;
}

PolygonSoup parse_obj(std::string_view text, const std::string& name) {
  LineReader lines(text);
  std::string_view raw;
  PolygonSoup soup;
  while (lines.next(raw)) {
    const auto tok = split_blanks(strip_comment(raw));
    if (tok.empty()) continue;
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

void check_ply_header(std::string_view bytes, const std::string& name) {
  LineReader lines(bytes);
  std::string_view raw;
  bool format = false, element = false;
  std::string element_name;
  while (lines.next(raw)) {
    const long line = lines.number();
    const auto tok = split_blanks(raw);
    auto bad = [&](const std::string& what) { return Error(name, at_line(line), what); };
    if (line == 1) {
      if (tok.size() != 1 || tok[0] != "ply") throw bad("a PLY file starts with the line 'ply'");
      continue;
    }
    if (tok.empty()) throw bad("empty line in the PLY header");
    const std::string_view key = tok[0];
    if (key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      if (format || tok.size() != 3 ||
          (tok[1] != "ascii" && tok[1] != "binary_little_endian" && tok[1] != "binary_big_endian"))
        throw bad("expected one 'format ascii|binary_little_endian|binary_big_endian VERSION'");
      format = true;
    } else if (key == "element") {
      const auto count = tok.size() == 3 ? parse_int(tok[2]) : std::nullopt;
      if (!format || !count || *count < 0 || *count > kMaxCount) throw bad("expected 'element NAME COUNT' after the format line");
      element = true;
      element_name = std::string(tok[1]);
    } else if (key == "property") {
      static const std::set<std::string_view> types = {"char",  "uchar",  "short",   "ushort",  "int",     "uint",
                                                       "float", "double", "int8",    "uint8",   "int16",   "uint16",
                                                       "int32", "uint32", "float32", "float64"};
      const bool list = tok.size() == 5 && tok[1] == "list" && types.count(tok[2]) && types.count(tok[3]);
      const bool scalar = tok.size() == 3 && types.count(tok[1]);
      if (!element || !(list || scalar))
        throw bad("expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME' in an element, with PLY's types");
      // CGAL reads coordinates only as floating point and indices only as integers.
      static const std::set<std::string_view> reals = {"float", "double", "float32", "float64"};
      const std::string_view prop = tok.back();
      if (element_name == "vertex" && (prop == "x" || prop == "y" || prop == "z") && !(scalar && reals.count(tok[1])))
        throw bad("vertex coordinate '" + std::string(prop) + "' must be a float or double property");
      if (element_name == "face" && (prop == "vertex_indices" || prop == "vertex_index") &&
          !(list && !reals.count(tok[2]) && !reals.count(tok[3])))
        throw bad("'" + std::string(prop) + "' must be a list of integers");
    } else if (key == "end_header") {
      if (!element) throw bad("the PLY header declares no element");
      return;
    } else {
      throw bad("unknown PLY header line '" + std::string(key) + "'");
    }
  }
  throw Error(name, "", "the PLY header has no end_header line");
}

}  // namespace glossa::mesh
