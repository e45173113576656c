#pragma once
// checkpoint.bin of the transient job (private to libs/cases): where to continue
// an interrupted or killed run. Layout (native byte order):
//   "RUBCKP01", int64 next_row, int64 bytes, int64 n, double wall, n doubles
// with next_row and bytes the history writer's position (rows written and the
// file's size then), wall the wall time spent so far, and the n doubles the
// marcher's save(). decode_checkpoint() checks the whole layout against the
// bytes it is given (a size that lies is an error, never an allocation).

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace rub::detail {

struct Checkpoint {
  long next_row = 0;
  long bytes = 0;
  double wall = 0.0;
  std::vector<double> state;
};

std::string encode_checkpoint(const Checkpoint& ck);
// Throws InputError "FILE: not a rubtm checkpoint (...)" for anything else.
Checkpoint decode_checkpoint(std::string_view bytes, const std::string& file);

// <dir>/checkpoint.bin, written atomically and durably.
void write_checkpoint(const std::filesystem::path& dir, const Checkpoint& ck);
// Throws InputError when `file` is missing ("no checkpoint to restart from") or bad.
Checkpoint read_checkpoint(const std::filesystem::path& file);

}  // namespace rub::detail
