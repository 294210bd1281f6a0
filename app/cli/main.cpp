// railflex: the command-line front end. Subcommands register themselves (command.h).
#include <algorithm>
#include <csignal>
#include <iostream>
#include <memory>

#include "app/cli/command.h"
#include "core/base/error.h"
#include "core/base/third_party.h"
#include "core/base/version.h"

namespace railflex::cli {
std::vector<CommandInfo>& commandRegistry() {
  static std::vector<CommandInfo> registry;
  return registry;
}
}  // namespace railflex::cli

namespace {

// "railflex <version>", then the linked libraries (for bug reports), as the GUI's About box lists them.
std::string versionText() {
  std::string text = std::string("railflex ") + railflex::kVersion + "\nbuilt with:";
  for (const auto& l : railflex::coreLibraries())
    text += "\n  " + l.name + (l.version.empty() ? "" : " " + l.version) + " (" + l.licence + ")";
  return text + "\n  CLI11 " CLI11_VERSION " (BSD-3-Clause)";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace railflex::cli;
  // A write past the file size limit (ulimit -f) fails with EFBIG and a message naming the file instead of
  // killing the program (docs/reliability.md).
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"RailFlex: railway vehicle dynamics with elastic wheelsets and elastic track", "railflex"};
  app.set_version_flag("--version", versionText());
  app.require_subcommand(1);

  auto& registry = commandRegistry();
  std::sort(registry.begin(), registry.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  std::vector<std::pair<CLI::App*, std::function<int()>>> runners;
  for (const auto& info : registry) {
    CLI::App* sub = app.add_subcommand(info.name, info.help);
    runners.emplace_back(sub, info.setup(*sub));
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kOk : kInvalidInput;
  }

  try {
    for (auto& [sub, run] : runners)
      if (sub->parsed()) return run();
  } catch (const railflex::InputError& e) {
    std::cerr << "error: invalid input\n" << e.what() << '\n';
    return kInvalidInput;
  } catch (const railflex::NumericalError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kNumericalFailure;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kSystemFailure;
  }
  return kOk;
}
