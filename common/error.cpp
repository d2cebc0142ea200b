#include "common/error.h"

namespace rayster {

namespace {
// "file: place: problem", leaving out the parts that are empty.
std::string format_message(const std::string& file, const std::string& place,
                           const std::string& problem) {
  std::string s;
  if (!file.empty()) s += file + ": ";
  if (!place.empty()) s += place + ": ";
  return s + problem;
}
}  // namespace

InputError::InputError(std::string file, std::string place, std::string problem)
    : std::runtime_error(format_message(file, place, problem)),
      file_(std::move(file)),
      place_(std::move(place)),
      problem_(std::move(problem)) {}

}  // namespace rayster
