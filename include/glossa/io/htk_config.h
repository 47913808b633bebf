// SPDX-License-Identifier: GPL-3.0-or-later
// HTK configuration files (-C): "KEY = value" lines, optionally "MODULE: KEY = value";
// '#' starts a comment. Keys are case-insensitive; values keep their case (quotes removed).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace glossa::io {

struct HtkConfig {
  std::map<std::string, std::string> values;  // upper-case key (module prefix dropped) -> value

  std::optional<std::string> get(const std::string& key) const;
  // T/TRUE/F/FALSE; throws glossa::Error on anything else.
  std::optional<bool> get_bool(const std::string& key) const;
};

HtkConfig read_htk_config(const std::string& path);
// Merges several -C files; later files win.
HtkConfig read_htk_configs(const std::vector<std::string>& paths);

}  // namespace glossa::io
