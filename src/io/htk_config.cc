// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/io/htk_config.h"

#include <cctype>
#include <vector>

#include "glossa/io/text_lines.h"
#include "glossa/util/error.h"
#include "glossa/util/text.h"

namespace glossa::io {

std::optional<std::string> HtkConfig::get(const std::string& key) const {
  std::string k = key;
  for (char& c : k) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  auto it = values.find(k);
  if (it == values.end()) return std::nullopt;
  return it->second;
}

std::optional<bool> HtkConfig::get_bool(const std::string& key) const {
  auto v = get(key);
  if (!v) return std::nullopt;
  std::string l = lower(*v);
  if (l == "t" || l == "true") return true;
  if (l == "f" || l == "false") return false;
  throw Error("configuration " + key + " = " + *v + ": expected T or F");
}

HtkConfig read_htk_config(const std::string& path) {
  HtkConfig c;
  TextLines lines = TextLines::read(path, {'#', true});
  while (lines.next()) {
    const std::string_view t = lines.line();
    auto eq = t.find('=');
    if (eq == std::string_view::npos) lines.fail("expected 'KEY = value'");
    std::string key(trim(t.substr(0, eq)));
    if (auto colon = key.rfind(':'); colon != std::string::npos) key = std::string(trim(key.substr(colon + 1)));
    std::string value(trim(t.substr(eq + 1)));
    if (value.size() >= 2 && (value.front() == '"' || value.front() == '\'') && value.back() == value.front())
      value = value.substr(1, value.size() - 2);
    if (key.empty()) lines.fail("empty configuration key");
    for (char& ch : key) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    c.values[key] = value;
  }
  return c;
}

HtkConfig read_htk_configs(const std::vector<std::string>& paths) {
  HtkConfig all;
  for (const auto& p : paths)
    for (auto& [k, v] : read_htk_config(p).values) all.values[k] = v;
  return all;
}

}  // namespace glossa::io
