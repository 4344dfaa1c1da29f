#pragma once
// Scripted input for the window (tests, demos): one command per line,
//   <frame> hold KEY | release KEY | press KEY | screenshot PATH | windowshot PATH
//           | minimise N | quit
// `screenshot` saves the rendered frame (as the P key does, no HUD);
// `windowshot` saves the whole window with the HUD on it.
// `minimise N` makes the next N frames see a 0 × 0 framebuffer (what an
// iconified window reports; Xvfb has no window manager to iconify with).
// `press` holds the key for that one frame. Frames count from 0 and must
// not decrease; '#' starts a comment. KEY is a name from gpu::keyNames()
// (W, SHIFT, 1, M, F11, ...). While a script runs the frame time is a fixed
// 1/30 s, so the same script walks the same path on every machine.
// A relative PATH is under --out when it is given (scriptOutputPath), else
// under the current folder.
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "engine/core/result.hpp"
#include "engine/gpu/keys.hpp"

namespace fovea::game {

struct ScriptCommand {
  enum class Kind { hold, release, press, screenshot, windowshot, minimise, quit };
  int frame = 0;
  Kind kind = Kind::hold;
  gpu::Key key = gpu::Key::W;  // hold, release, press
  std::string argument;        // screenshot path
  int frames = 0;              // minimise
};

core::Result<std::vector<ScriptCommand>> parseInputScript(const std::string& text,
                                                          const std::string& source);
core::Result<std::vector<ScriptCommand>> loadInputScript(const std::filesystem::path& file);

// Where a screenshot or windowshot command writes: `argument` as it is when
// absolute or when there is no --out (`out` empty), else under `out`.
std::filesystem::path scriptOutputPath(const std::filesystem::path& argument,
                                       const std::filesystem::path& out);

// Plays the commands frame by frame: the keys held now, and what else is due.
class InputScript {
 public:
  explicit InputScript(std::vector<ScriptCommand> commands) : commands_(std::move(commands)) {}
  // Advances to `frame`; returns the screenshot and quit commands due then.
  std::vector<ScriptCommand> advance(int frame);
  bool keyDown(gpu::Key key) const { return held_.count(key) || pressed_.count(key); }

 private:
  std::vector<ScriptCommand> commands_;
  std::size_t next_ = 0;
  std::set<gpu::Key> held_, pressed_;
};

}  // namespace fovea::game
