#pragma once
// The line and number scanning that fovea's text mesh readers share (OFF,
// ASCII PLY, OBJ, ASCII STL): a file as lines of words with their line
// numbers, and numbers that must fill their whole word. Each call advances
// by at least one line, so a reader's loop ends with the file.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstddef>
#include <string_view>
#include <system_error>
#include <vector>

namespace fovea::assets {

class TextLines {
 public:
  // `comment`: the character that starts a comment running to the end of
  // its line ('#' for OFF and OBJ), or '\0' for none.
  explicit TextLines(std::string_view bytes, char comment = '\0', std::size_t firstLine = 1)
      : bytes_(bytes), comment_(comment), number_(firstLine - 1) {}

  // The next line with any words; false at the end of the file.
  bool next(std::vector<std::string_view>& words) {
    words.clear();
    while (words.empty() && at_ < bytes_.size()) {
      const std::size_t end = std::min(bytes_.find('\n', at_), bytes_.size());
      std::string_view line = bytes_.substr(at_, end - at_);
      at_ = end + 1;
      ++number_;
      if (comment_ != '\0') line = line.substr(0, line.find(comment_));
      split(line, words);
    }
    return !words.empty();
  }
  // The line the last next() returned.
  std::size_t number() const { return number_; }

  static void split(std::string_view line, std::vector<std::string_view>& words) {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      const std::size_t start = i;
      while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      if (i > start) words.push_back(line.substr(start, i - start));
    }
  }

 private:
  std::string_view bytes_;
  char comment_;
  std::size_t at_ = 0;
  std::size_t number_;
};

// The whole word as one T; a leading '+' is allowed (from_chars refuses it,
// but writers print "+1.5e-3"). Floating-point words may spell nan or inf:
// readers check finiteness themselves, to say where.
template <typename T>
bool parseWhole(std::string_view word, T& value) {
  if (word.size() > 1 && word[0] == '+' && word[1] != '-') word.remove_prefix(1);
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
  return error == std::errc{} && end == word.data() + word.size();
}

}  // namespace fovea::assets
