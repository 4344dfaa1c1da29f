#include "game/input_script.hpp"

#include <GLFW/glfw3.h>

#include <map>
#include <sstream>

#include "engine/core/file.hpp"

namespace fovea::game {
namespace {

const std::map<std::string, int>& keyTable() {
  static const std::map<std::string, int> table = {{"W", GLFW_KEY_W},
                                                   {"A", GLFW_KEY_A},
                                                   {"S", GLFW_KEY_S},
                                                   {"D", GLFW_KEY_D},
                                                   {"UP", GLFW_KEY_UP},
                                                   {"DOWN", GLFW_KEY_DOWN},
                                                   {"LEFT", GLFW_KEY_LEFT},
                                                   {"RIGHT", GLFW_KEY_RIGHT},
                                                   {"SHIFT", GLFW_KEY_LEFT_SHIFT},
                                                   {"J", GLFW_KEY_J},
                                                   {"L", GLFW_KEY_L},
                                                   {"I", GLFW_KEY_I},
                                                   {"K", GLFW_KEY_K},
                                                   {"0", GLFW_KEY_0},
                                                   {"1", GLFW_KEY_1},
                                                   {"2", GLFW_KEY_2},
                                                   {"3", GLFW_KEY_3},
                                                   {"4", GLFW_KEY_4},
                                                   {"5", GLFW_KEY_5},
                                                   {"M", GLFW_KEY_M},
                                                   {"B", GLFW_KEY_B},
                                                   {"V", GLFW_KEY_V},
                                                   {"G", GLFW_KEY_G},
                                                   {"H", GLFW_KEY_H},
                                                   {"P", GLFW_KEY_P},
                                                   {"TAB", GLFW_KEY_TAB},
                                                   {"F9", GLFW_KEY_F9},
                                                   {"F11", GLFW_KEY_F11},
                                                   {"ESCAPE", GLFW_KEY_ESCAPE},
                                                   {"LBRACKET", GLFW_KEY_LEFT_BRACKET},
                                                   {"RBRACKET", GLFW_KEY_RIGHT_BRACKET}};
  return table;
}

}  // namespace

int keyFromName(const std::string& name) {
  const auto it = keyTable().find(name);
  return it == keyTable().end() ? -1 : it->second;
}

std::string keyNames() {
  std::string names;
  for (const auto& [name, key] : keyTable()) names += (names.empty() ? "" : " ") + name;
  return names;
}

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
      command.key = keyFromName(argument);
      if (command.key < 0)
        return core::fail(where, "unknown key \"", argument, "\" (keys: ", keyNames(), ")");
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
