#include "game/input_script.hpp"

#include <optional>
#include <sstream>

#include "engine/core/file.hpp"

namespace fovea::game {

core::Result<std::vector<ScriptCommand>> parseInputScript(const std::string& text,
                                                          const std::string& source) {
  std::vector<ScriptCommand> commands;
  std::istringstream lines(text);
  std::string line;
  int lineNumber = 0;
  while (std::getline(lines, line)) {
    ++lineNumber;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::string frameText, verb, argument;
    if (!(words >> frameText)) continue;
    const std::string where = source + ":" + std::to_string(lineNumber) + ": ";
    char* end = nullptr;
    const long frame = std::strtol(frameText.c_str(), &end, 10);
    if (end == frameText.c_str() || *end != '\0' || frame < 0)
      return core::fail(where, "expected a frame number, found \"", frameText, "\"");
    if (!commands.empty() && frame < commands.back().frame)
      return core::fail(where, "frame ", frame, " comes before frame ", commands.back().frame);
    if (!(words >> verb)) return core::fail(where, "a frame number without a command");
    words >> argument;
    std::string extra;
    if (words >> extra) return core::fail(where, "unexpected \"", extra, "\"");
    ScriptCommand command;
    command.frame = static_cast<int>(frame);
    if (verb == "hold" || verb == "release" || verb == "press") {
      command.kind = verb == "hold"      ? ScriptCommand::Kind::hold
                     : verb == "release" ? ScriptCommand::Kind::release
                                         : ScriptCommand::Kind::press;
      const std::optional<gpu::Key> key = gpu::keyFromName(argument);
      if (!key)
        return core::fail(where, "unknown key \"", argument, "\" (keys: ", gpu::keyNames(), ")");
      command.key = *key;
    } else if (verb == "screenshot" || verb == "windowshot") {
      if (argument.empty()) return core::fail(where, verb, " needs a file name");
      command.kind =
          verb == "screenshot" ? ScriptCommand::Kind::screenshot : ScriptCommand::Kind::windowshot;
      command.argument = argument;
    } else if (verb == "minimise") {
      char* last = nullptr;
      const long n = std::strtol(argument.c_str(), &last, 10);
      if (argument.empty() || *last != '\0' || n < 1 || n > 100000)
        return core::fail(where, "minimise needs a frame count from 1 to 100000, found \"",
                          argument, "\"");
      command.kind = ScriptCommand::Kind::minimise;
      command.frames = static_cast<int>(n);
    } else if (verb == "quit") {
      if (!argument.empty())
        return core::fail(where, "quit takes nothing, found \"", argument, "\"");
      command.kind = ScriptCommand::Kind::quit;
    } else {
      return core::fail(where, "unknown command \"", verb,
                        "\" (hold, release, press, screenshot, windowshot, minimise, quit)");
    }
    commands.push_back(command);
  }
  return commands;
}

std::filesystem::path scriptOutputPath(const std::filesystem::path& argument,
                                       const std::filesystem::path& out) {
  if (argument.is_absolute() || out.empty()) return argument;
  return out / argument;
}

core::Result<std::vector<ScriptCommand>> loadInputScript(const std::filesystem::path& file) {
  auto text = core::readTextFile(file);
  if (!text) return std::unexpected(text.error());
  return parseInputScript(*text, file.string());
}

std::vector<ScriptCommand> InputScript::advance(int frame) {
  pressed_.clear();
  std::vector<ScriptCommand> due;
  while (next_ < commands_.size() && commands_[next_].frame <= frame) {
    const ScriptCommand& command = commands_[next_++];
    switch (command.kind) {
      case ScriptCommand::Kind::hold: held_.insert(command.key); break;
      case ScriptCommand::Kind::release: held_.erase(command.key); break;
      case ScriptCommand::Kind::press: pressed_.insert(command.key); break;
      default: due.push_back(command); break;
    }
  }
  return due;
}

}  // namespace fovea::game
