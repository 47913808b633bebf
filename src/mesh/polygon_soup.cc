#include "glossa/mesh/polygon_soup.h"

#include <cmath>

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

}  // namespace glossa::mesh
