// error.h: one kind of error for bad input, carrying the file, the place and the problem.
//
// Every loader throws InputError; the `rayster` program prints what() once and exits 2.
#pragma once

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

// Exit code for bad input (DESIGN.md / the issues: "one message, exit 2").
inline constexpr int kExitBadInput = 2;

}  // namespace rayster
