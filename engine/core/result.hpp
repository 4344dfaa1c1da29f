#pragma once
// Error + Result<T>: everything that reads outside input returns Result<T>.
// The message names the source (file, socket, command line), the place in it,
// what was found and what was expected.
#include <expected>
#include <sstream>
#include <string>
#include <utility>

namespace fovea::core {

struct Error {
  std::string message;
};

template <class T>
using Result = std::expected<T, Error>;

// Concatenates its arguments with operator<< into one message.
template <class... Parts>
std::string concat(const Parts&... parts) {
  std::ostringstream out;
  (out << ... << parts);
  return out.str();
}

// `return fail("file.json: line 3: expected a number, found \"x\"");`
template <class... Parts>
std::unexpected<Error> fail(const Parts&... parts) {
  return std::unexpected(Error{concat(parts...)});
}

// Prefixes an error with its context: `return prefix(r.error(), "scene.json: ")`.
inline std::unexpected<Error> prefixed(const Error& error, const std::string& context) {
  return std::unexpected(Error{context + error.message});
}

}  // namespace fovea::core
