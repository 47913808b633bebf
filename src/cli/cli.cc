// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli.h"

#include <cstdio>
#include <iostream>
#include <memory>

#include "glossa/util/error.h"
#include "glossa/util/version.h"

namespace glossa::cli {
namespace {

// Every program's description carries its own "Usage:" line, with the HTK-style switches in
// it; CLI11's generic one would say it a second time.
class DescribedUsage : public CLI::Formatter {
 public:
  std::string make_usage(const CLI::App*, std::string) const override { return ""; }
};

}  // namespace

int run(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  const std::string program = app.get_name();
  app.formatter(std::make_shared<DescribedUsage>());
  app.set_version_flag("--version", version_line(program), "print the version and the revision built from, and exit");
  try {
    app.parse(argc, argv);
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
