// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli.h"

#include <cstdio>
#include <iostream>
#include <map>
#include <memory>

#include "glossa/util/error.h"
#include "glossa/util/text.h"
#include "glossa/util/version.h"

namespace glossa::cli {
namespace {

// Every program's description carries its own "Usage:" line, with the HTK-style switches in
// it; CLI11's generic one would say it a second time.
class DescribedUsage : public CLI::Formatter {
 public:
  std::string make_usage(const CLI::App*, std::string) const override { return ""; }
};

// The number-run options of each app (add_number_run): their names and longest runs
std::map<const CLI::App*, std::vector<std::pair<std::string, std::size_t>>>& number_runs() {
  static std::map<const CLI::App*, std::vector<std::pair<std::string, std::size_t>>> runs;
  return runs;
}

// argv with the numbers after each number-run option joined into one argument
std::vector<std::string> joined_number_runs(const CLI::App& app, int argc, char** argv) {
  std::vector<std::string> args(argv, argv + argc);
  for (const auto& [name, most] : number_runs()[&app])
    for (std::size_t k = 1; k + 1 < args.size(); ++k) {
      if (args[k] != name) continue;
      std::size_t n = 0;
      while (n < most && k + 1 + n < args.size() && parse_double(args[k + 1 + n])) ++n;
      for (std::size_t j = 1; j < n; ++j) args[k + 1] += "," + args[k + 1 + j];
      if (n > 1) args.erase(args.begin() + static_cast<long>(k + 2), args.begin() + static_cast<long>(k + 1 + n));
    }
  return args;
}

}  // namespace

CLI::Option* add_number_run(CLI::App& app, const std::string& name, std::vector<double>& values, std::size_t most,
                            const std::string& description) {
  number_runs()[&app].push_back({name, most});
  return app.add_option_function<std::string>(
      name,
      [&values, name](const std::string& joined) {
        values.clear();
        for (std::size_t at = 0; at <= joined.size();) {
          const std::size_t comma = std::min(joined.find(',', at), joined.size());
          const auto x = parse_double(std::string_view(joined).substr(at, comma - at));
          if (!x) throw CLI::ValidationError(name, "expected numbers, found '" + joined + "'");
          values.push_back(*x);
          at = comma + 1;
        }
      },
      description);
}

int run(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  const std::string program = app.get_name();
  app.formatter(std::make_shared<DescribedUsage>());
  app.set_version_flag("--version", version_line(program), "print the version and the revision built from, and exit");
  std::vector<std::string> args = joined_number_runs(app, argc, argv);
  std::vector<char*> joined;
  for (std::string& a : args) joined.push_back(a.data());
  try {
    app.parse(static_cast<int>(joined.size()), joined.data());
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << program << ": " << e.what() << "\n" << program << ": run '" << program << " --help' for usage\n";
    return 2;
  }
  try {
    return body();
  } catch (const CLI::ParseError& e) {  // option checks done after parsing
    std::cerr << program << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return 1;
  }
}

void echo_command_line(int argc, char** argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) {
    if (i) line += ' ';
    line += argv[i];
  }
  std::cerr << line << "\n";
}

void warn(const std::string& program, const std::string& message) { std::cerr << program << ": " << message << "\n"; }

void Batch::item(const std::function<void()>& work) {
  try {
    work();
    ++done_;
  } catch (const Reported&) {
    ++errors_;
  } catch (const std::exception& e) {
    ++errors_;
    warn(program_, e.what());
  }
}

int Batch::finish() const {
  std::cerr << program_ << ": Done " << done_ << " files, " << errors_ << " with errors\n";
  return (done_ == 0 && errors_ > 0) ? 1 : 0;
}

}  // namespace glossa::cli
