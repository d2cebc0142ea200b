#include "common/error.h"

#include <fmt/core.h>

namespace rayster {

namespace {

// Length of the UTF-8 sequence that starts at s[i], or 0 when the bytes there are not one
// (a stray continuation byte, an overlong or truncated sequence).
std::size_t utf8_length(const std::string& s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  std::size_t n = c < 0x80           ? 1
                  : (c >> 5) == 0x6  ? 2
                  : (c >> 4) == 0xE  ? 3
                  : (c >> 3) == 0x1E ? 4
                                     : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  if (n == 2 && c < 0xC2) return 0;                         // overlong
  if (n == 3 && c == 0xE0 && byte(i + 1) < 0xA0) return 0;  // overlong
  if (n == 4 && (c > 0xF4 || (c == 0xF0 && byte(i + 1) < 0x90))) return 0;
  return n;
}

// "file: place: problem", leaving out the parts that are empty.
std::string format_message(const std::string& file, const std::string& place,
                           const std::string& problem) {
  std::string s;
  if (!file.empty()) s += printable(file, kMaxMessagePart) + ": ";
  if (!place.empty()) s += printable(place, kMaxMessagePart) + ": ";
  return s + printable(problem, 2 * kMaxMessagePart);
}

}  // namespace

std::string printable(const std::string& text, std::size_t max_chars) {
  std::string s;
  std::size_t chars = 0;
  for (std::size_t i = 0; i < text.size();) {
    if (chars == max_chars) return s + "…";
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const std::size_t n = utf8_length(text, i);
    if (c == '\n') {
      s += "\\n";
    } else if (c == '\r') {
      s += "\\r";
    } else if (c == '\t') {
      s += "\\t";
    } else if (n == 0 || c < 0x20 || c == 0x7F) {
      s += fmt::format("\\x{:02x}", c);  // a control byte, or a byte that is not UTF-8
    } else {
      s.append(text, i, n);
      i += n;
      ++chars;
      continue;
    }
    ++i;
    ++chars;
  }
  return s;
}

InputError::InputError(std::string file, std::string place, std::string problem)
    : std::runtime_error(format_message(file, place, problem)),
      file_(std::move(file)),
      place_(std::move(place)),
      problem_(std::move(problem)) {}

}  // namespace rayster
