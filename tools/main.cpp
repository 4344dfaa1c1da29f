// `fovea SUBCOMMAND [options]`: the engine's command-line tool. CLI11 parses
// the command line against every registered subcommand (tools/cli.hpp);
// the chosen one's Run does the work.
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "engine/gpu/debug.hpp"
#include "tools/cli.hpp"

namespace {

using namespace fovea;

// A command line CLI11 refused. Its wording for what it checks itself
// (unknown option, missing value, required option) is kept, with a pointer
// to the help; the option readers' errors already say what was expected.
int reportParseError(const CLI::App& app, const CLI::ParseError& error, const std::string& first) {
  const auto chosen = app.get_subcommands();
  if (chosen.empty() && !first.starts_with("-")) {
    std::fprintf(stderr, "fovea: unknown command \"%s\"\n\n", first.c_str());
    std::fputs(app.help().c_str(), stdout);
    return 1;
  }
  const std::string name = chosen.empty() ? "" : " " + chosen.front()->get_name();
  std::string message = error.what();
  if (!dynamic_cast<const CLI::ValidationError*>(&error))
    message += " (see `fovea" + name + " --help`)";
  std::fprintf(stderr, "fovea%s: %s\n", name.c_str(), message.c_str());
  return 1;
}

// Subcommands allow extras so that what CLI11 did not take is reported here,
// in the order typed: every unknown option, else the first stray argument.
core::Result<void> checkNothingLeft(const CLI::App& command) {
  const std::vector<std::string> left = command.remaining();
  if (left.empty()) return {};
  const std::string help = "(see `fovea " + command.get_name() + " --help`";
  std::string unknown;
  for (const auto& arg : left)
    if (arg.size() > 1 && arg.front() == '-') unknown += (unknown.empty() ? "" : ", ") + arg;
  if (!unknown.empty())
    return core::fail("unknown option ", unknown, " ", help, " for the accepted options)");
  return core::fail("unexpected argument \"", left.front(), "\" ", help, ")");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fovea: the engine's command-line tool; `fovea COMMAND --help` lists its options",
               "fovea"};
  // For every subcommand's options: --help shows the default, and the
  // later of a repeated option wins, as it did before CLI11.
  app.option_defaults()->always_capture_default()->multi_option_policy(
      CLI::MultiOptionPolicy::TakeLast);
  app.require_subcommand(1);
  std::map<const CLI::App*, cli::Run> runs;
  for (const auto& [name, command] : cli::commands()) {
    CLI::App* sub = app.add_subcommand(name, command.summary);
    sub->allow_extras();
    runs[sub] = command.declare(*sub);
  }
  const std::string first = argc > 1 ? argv[1] : "";
  if (argc < 2 || first == "help") {
    std::fputs(app.help().c_str(), stdout);
    return argc < 2 ? 1 : 0;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& help) {
    return app.exit(help);
  } catch (const CLI::ParseError& error) {
    return reportParseError(app, error, first);
  }
  const CLI::App* chosen = app.get_subcommands().front();
  if (auto left = checkNothingLeft(*chosen); !left)
    return cli::reportError(chosen->get_name(), left.error());
  return gpu::exitStatusAfterGlErrors("fovea " + chosen->get_name(),
                                      runs.at(chosen)(cli::commandLine(argc, argv)));
}
