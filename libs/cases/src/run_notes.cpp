#include "rub/cases/run_notes.hpp"

#include <algorithm>
#include <ostream>

#include "json.hpp"

namespace rub {

RunNotes::RunNotes(std::string program, bool quiet, const std::vector<std::string>& initial)
    : program_(std::move(program)), quiet_(quiet) {
  for (const std::string& n : initial) add(n);
}

void RunNotes::add(std::string text) {
  if (std::find(notes_.begin(), notes_.end(), text) == notes_.end())
    notes_.push_back(std::move(text));
}

void RunNotes::print_new(std::ostream& err) {
  for (; printed_ < notes_.size(); ++printed_)
    if (!quiet_) err << program_ << ": note: " << notes_[printed_] << "\n";
  err.flush();
}

std::string RunNotes::json() const {
  std::string out = "[";
  for (size_t i = 0; i < notes_.size(); ++i)
    out += (i ? ", " : "") + detail::json_string(notes_[i]);
  return out + "]";
}

}  // namespace rub
