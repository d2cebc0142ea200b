// error.h: one kind of error for bad input, carrying the file, the place and the problem.
//
// Every loader throws InputError; the `rayster` program prints what() once and exits 2.
// what() is always one line of readable length: the parts are passed through printable().
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace rayster {

class InputError : public std::runtime_error {
 public:
  // file: the file at fault ("" when the input is not a file, e.g. a command-line value).
  // place: where in it: a JSON path ("/objects/2/shape/slices") or "line 12, column 5".
  // problem: what is wrong, in words a student can act on.
  InputError(std::string file, std::string place, std::string problem);

  const std::string& file() const { return file_; }
  const std::string& place() const { return place_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_, place_, problem_;
};

// Text as a one-line message may echo it: control characters escaped (\n, \r, \t, \xNN), bytes
// that are not UTF-8 shown as \xNN, and cut after `max_chars` characters with an ellipsis.
std::string printable(const std::string& text, std::size_t max_chars);

// How many characters of a file name or a place an InputError's message shows (the problem
// gets twice as many); a longer one is cut with an ellipsis.
inline constexpr std::size_t kMaxMessagePart = 160;

// Exit code for bad input: one message, exit 2 (README.md, "Using it").
inline constexpr int kExitBadInput = 2;

}  // namespace rayster
