// tools/bench/progress: what a phase prints depends on where stderr goes.
// On a terminal (a real pseudo-terminal from openpty) the bar is redrawn in
// place with '\r'; in a file or a pipe nothing is printed per step and each
// phase ends with one line holding its time.
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <regex>
#include <string>
#include <vector>

#include "tools/bench/progress.hpp"

namespace {

using fovea::tools::ProgressBar;

constexpr int kSteps = 2000;

// Three phases of kSteps updates each, the last stopped at 40 % (as Ctrl-C
// stops one).
void runPhases(std::FILE* out) {
  for (const char* label : {"  ray-traced AO", "  height-field AO"}) {
    ProgressBar bar(label, kSteps, out);
    for (int i = 1; i <= kSteps; ++i) bar.update(i);
    bar.finish();
    bar.finish();  // a second call prints nothing
  }
  ProgressBar frames("  frames", kSteps, out);
  for (int i = 1; i <= kSteps * 2 / 5; ++i) frames.update(i);
  frames.finish();
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
    lines.push_back(text.substr(start, end - start));
  EXPECT_EQ(start, text.size()) << "the output does not end with a newline: " << text;
  return lines;
}

// The log of a redirected run: no '\r', one line per phase with its time.
void expectOneLinePerPhase(const std::string& log) {
  EXPECT_EQ(log.find('\r'), std::string::npos) << log;
  const std::vector<std::string> lines = splitLines(log);
  ASSERT_EQ(lines.size(), 3u) << log;
  const std::regex doneIn("(  ray-traced AO|  height-field AO): done in [0-9]+\\.[0-9] s");
  EXPECT_TRUE(std::regex_match(lines[0], doneIn)) << lines[0];
  EXPECT_TRUE(std::regex_match(lines[1], doneIn)) << lines[1];
  EXPECT_EQ(lines[0].substr(0, 15), "  ray-traced AO");
  EXPECT_EQ(lines[1].substr(0, 17), "  height-field AO");
  EXPECT_TRUE(std::regex_match(lines[2], std::regex("  frames: stopped at 40 % after [0-9.]+ s")))
      << lines[2];
}

TEST(Progress, FileGetsOneLinePerPhaseAndNoRedraws) {
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  {
    ProgressBar bar("  frames", kSteps, file);
    for (int i = 1; i < kSteps; ++i) bar.update(i);
    std::fflush(file);
    EXPECT_EQ(std::ftell(file), 0) << "a step printed something into the file";
  }
  runPhases(file);
  std::fflush(file);
  std::string log(static_cast<std::size_t>(std::ftell(file)), '\0');
  std::rewind(file);
  ASSERT_EQ(std::fread(log.data(), 1, log.size(), file), log.size());
  std::fclose(file);
  expectOneLinePerPhase(log);
}

TEST(Progress, PipeGetsOneLinePerPhaseAndNoRedraws) {
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  std::FILE* writer = fdopen(fds[1], "w");
  ASSERT_NE(writer, nullptr);
  runPhases(writer);  // three short lines: far below the pipe's buffer
  std::fclose(writer);
  std::string log;
  char buffer[4096];
  for (ssize_t n; (n = read(fds[0], buffer, sizeof buffer)) > 0;)
    log.append(buffer, static_cast<std::size_t>(n));
  close(fds[0]);
  expectOneLinePerPhase(log);
}

// Everything the terminal has been sent so far (the writes came before).
std::string drain(int master) {
  std::string text;
  char buffer[4096];
  pollfd ready{.fd = master, .events = POLLIN, .revents = 0};
  while (poll(&ready, 1, 500) == 1) {
    const ssize_t n = read(master, buffer, sizeof buffer);
    if (n <= 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

TEST(Progress, TerminalGetsTheBarRedrawnInPlace) {
  int master = -1, slave = -1;
  ASSERT_EQ(openpty(&master, &slave, nullptr, nullptr, nullptr), 0);
  termios raw{};
  ASSERT_EQ(tcgetattr(slave, &raw), 0);
  cfmakeraw(&raw);  // bytes as written: no "\n" -> "\r\n" on output
  ASSERT_EQ(tcsetattr(slave, TCSANOW, &raw), 0);
  std::FILE* terminal = fdopen(slave, "w");
  ASSERT_NE(terminal, nullptr);
  runPhases(terminal);
  std::fflush(terminal);
  const std::string screen = drain(master);
  std::fclose(terminal);
  close(master);

  // Three bars, each its own line, each redrawn in place: a '\r' starts every
  // redraw; the first step draws at once and finish() draws where the phase
  // ended, so every bar is drawn at least twice.
  const std::vector<std::string> lines = splitLines(screen);
  ASSERT_EQ(lines.size(), 3u) << screen;
  const char* labels[] = {"  ray-traced AO [", "  height-field AO [", "  frames ["};
  const char* ends[] = {"100%", "100%", " 40%"};
  for (int i = 0; i < 3; ++i) {
    const std::string& line = lines[static_cast<std::size_t>(i)];
    EXPECT_EQ(line.find("done in"), std::string::npos) << line;
    EXPECT_GE(std::count(line.begin(), line.end(), '\r'), 2) << line;
    ASSERT_EQ(line.front(), '\r') << line;
    const std::string last = line.substr(line.rfind('\r') + 1);  // what stays on screen
    EXPECT_EQ(last.rfind(labels[i], 0), 0u) << last;
    EXPECT_NE(last.find(ends[i]), std::string::npos) << last;
    EXPECT_NE(last.find("elapsed"), std::string::npos) << last;
  }
}

TEST(Progress, DurationsReadAsSecondsOrMinutes) {
  EXPECT_EQ(fovea::tools::formatDuration(0.04), "0.0 s");
  EXPECT_EQ(fovea::tools::formatDuration(3.46), "3.5 s");
  EXPECT_EQ(fovea::tools::formatDuration(12.4), "12 s");
  EXPECT_EQ(fovea::tools::formatDuration(65.0), "1:05");
  EXPECT_EQ(fovea::tools::formatDuration(std::numeric_limits<double>::infinity()), "?");
}

}  // namespace
