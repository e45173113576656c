#pragma once
// RunNotes: what a run says about itself that the user did not ask for -- an
// approximation that stays, a substitution made, a default that decides the
// physics (issue 16: "where an approximation stays, the run says so"). Each
// note is one sentence; it is printed once on stderr ("rubtm: note: ...") and
// listed, in the order added, in summary.json as "notes": [...].
//
// Anyone may add a note: the case loader puts what it knows about the case in
// Case::notes (the model, damping, elements, schedule), and a job starts its
// RunNotes from them and adds what it finds while running. A note added twice
// is kept once.

#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace rub {

class RunNotes {
 public:
  // program: "rubtm" or "rubhb" (the stderr prefix); quiet: never print.
  RunNotes(std::string program, bool quiet, const std::vector<std::string>& initial = {});

  // Adds a note (ignored when the same text is there already).
  void add(std::string text);
  // Prints the notes not printed yet, one line each: "<program>: note: <text>".
  void print_new(std::ostream& err);
  const std::vector<std::string>& all() const { return notes_; }
  // The JSON array of the notes: ["...", "..."] ([] when none).
  std::string json() const;

 private:
  std::string program_;
  bool quiet_;
  std::vector<std::string> notes_;
  size_t printed_ = 0;
};

}  // namespace rub
