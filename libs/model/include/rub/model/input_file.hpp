#pragma once
// Resource bounds on input files (issue 15): every reader of a file a user
// gives (case files, point files, matrix files, DOF maps, tables, checkpoints)
// checks it here before reading, so that a FIFO, a device or a 10 GB file is a
// clear InputError (exit 2) and never an endless read or an out-of-memory kill.
// Matrix readers also bound the dimensions a header may declare, so a lying
// header cannot ask for a large allocation either.
//
// The limits can be raised for one run with the environment variable
// RUB_MAX_INPUT_MB (a number of MiB) for files that really are that large.

#include <cstdint>
#include <filesystem>
#include <string_view>

namespace rub {

// Default byte limits by kind of file.
inline constexpr std::uintmax_t kMaxCaseFileBytes = std::uintmax_t(16)
                                                    << 20;  // TOML case and point files
inline constexpr std::uintmax_t kMaxTableFileBytes = std::uintmax_t(256)
                                                     << 20;  // CSV tables, DOF maps
inline constexpr std::uintmax_t kMaxMatrixFileBytes = std::uintmax_t(4) << 30;  // .mtx, .pch, .op4
// Largest matrix dimension (rows or columns) a matrix file may declare.
inline constexpr long long kMaxMatrixDimension = 1'000'000;

// The limit in force for a kind: `limit`, or RUB_MAX_INPUT_MB when it is set.
std::uintmax_t input_limit(std::uintmax_t limit);

// Returns the size of `path` after checking it is a regular file (or a symlink
// to one) of at most input_limit(limit) bytes. Throws InputError naming the
// file, what it is, its size and the limit. `what` names the kind in messages
// ("case file", "matrix file", ...).
std::uintmax_t check_input_file(const std::filesystem::path& path, std::uintmax_t limit,
                                std::string_view what);

}  // namespace rub
