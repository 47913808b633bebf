// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/tree/context.h"

namespace glossa::tree {

std::string centre_phone(const std::string& name) {
  std::size_t start = name.find('-');
  start = start == std::string::npos ? 0 : start + 1;
  std::size_t end = name.find('+', start);
  return name.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

io::Labels expand_triphones(const io::Labels& in, const ContextOptions& o) {
  io::Labels out = in;
  auto neighbour = [&](std::size_t k, int step) -> const std::string* {
    for (long j = static_cast<long>(k) + step; j >= 0 && j < static_cast<long>(in.size()); j += step)
      if (!o.skip.count(in[j].name)) return &in[j].name;
    return nullptr;
  };
  for (std::size_t k = 0; k < in.size(); ++k) {
    const std::string& c = in[k].name;
    if (o.independent.count(c)) continue;
    const std::string* l = neighbour(k, -1);
    const std::string* r = neighbour(k, +1);
    out[k].name = (l ? *l + "-" : "") + c + (r ? "+" + *r : "");
  }
  return out;
}

std::vector<std::string> all_triphones(const std::vector<std::string>& phones, const ContextOptions& o) {
  std::vector<std::string> out;
  for (const auto& c : phones) {
    if (o.skip.count(c)) {
      out.push_back(c);
      continue;
    }
    if (o.independent.count(c)) {
      out.push_back(c);
      continue;
    }
    for (const auto& l : phones) {
      if (o.skip.count(l)) continue;
      for (const auto& r : phones) {
        if (o.skip.count(r)) continue;
        out.push_back(l + "-" + c + "+" + r);
      }
    }
  }
  return out;
}

}  // namespace glossa::tree
