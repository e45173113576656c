#pragma once
// Output folders that two runs cannot clobber and files no reader sees half-written
// (DESIGN.md "Results"; issue 15). Every writer of a result file uses this unit:
//
//  - OutputLock: one run per output folder. A run holds <dir>/rub.lock (an
//    advisory flock on it, plus a line naming the program, pid, host and start
//    time) for as long as it writes there; a second run into the folder is
//    refused with an InputError naming the holder (exit 2). The kernel drops the
//    flock when its process dies, so a lock left by a killed run (kill -9, a
//    crash) is stale by construction: it is taken over, and note() says whose
//    it was. On a file system without flock the pid is checked instead (a lock
//    of a dead pid on this host is stale; one from another host is refused).
//  - AtomicFile / write_file_atomically: whole-file results (summary.json,
//    case.toml, fft.csv, point files, checkpoints) are written to a temporary
//    name beside the target (".NAME.PID.tmp") and renamed over it, so a reader
//    sees the old file or the new one, never a part of either.
//  - RowFile: append-only tables (history.csv, frf.csv, contacts.csv, ...):
//    rows are gathered in memory and handed to the OS only as whole rows (at
//    most `max_delay` seconds after they were added, and at flush()), so a
//    reader, a stopped run and a restart see the header and complete rows.
//    resume() cuts the file back to a checkpoint's byte position.
//
// Write failures (disk full, permissions) throw InputError naming the file.

#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>
#include <string_view>

#include "rub/model/error.hpp"

namespace rub {

// The InputError of a folder whose lock a live run holds (exit 2 like any other;
// a study tells it apart: that case is running elsewhere).
class FolderInUse : public InputError {
 public:
  using InputError::InputError;
};

class OutputLock {
 public:
  static constexpr const char* kFileName = "rub.lock";

  // Creates `dir` when missing and takes its lock for `program` ("rubtm").
  // Throws FolderInUse "DIR: in use by rubtm (pid 123 on host h, started ...)"
  // when a live run holds it. Removes temporaries left in `dir` by dead runs.
  OutputLock(const std::filesystem::path& dir, std::string_view program);
  ~OutputLock();  // removes the lock file and releases the lock
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

  // Empty, or "took over the stale lock of rubtm (pid 123 on host h, started
  // ...), which is no longer running" when a dead run's lock was found.
  const std::string& note() const { return note_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  int fd_ = -1;
  std::string note_;
};

// Writes `content` to `file` through a temporary name and a rename. durable:
// fsync the data before the rename (checkpoints), so that even a power cut
// leaves the old or the new file.
void write_file_atomically(const std::filesystem::path& file, std::string_view content,
                           bool durable = false);

// The same as a stream: write into stream(), then commit(). Without commit()
// (an exception on the way) the target is left as it was.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path file, bool durable = false)
      : file_(std::move(file)), durable_(durable) {}
  std::ostream& stream() { return text_; }
  void commit() { write_file_atomically(file_, text_.view(), durable_); }

 private:
  std::filesystem::path file_;
  bool durable_;
  std::ostringstream text_;
};

class RowFile {
 public:
  // Rows wait in memory at most max_delay seconds of wall time (and 64 KiB).
  explicit RowFile(double max_delay = 0.25) : max_delay_(max_delay) {}
  ~RowFile();  // flushes (errors ignored) and closes
  RowFile(const RowFile&) = delete;
  RowFile& operator=(const RowFile&) = delete;

  // Creates or truncates `file` and writes `header` (without its line end) at once.
  void create(const std::filesystem::path& file, std::string_view header);
  // Continues `file` after its first `bytes` bytes (a checkpoint's position); what
  // follows them is cut off. Throws InputError when the file is shorter.
  void resume(const std::filesystem::path& file, std::uintmax_t bytes);
  // Appends one row (without its line end).
  void add_row(std::string_view row);
  // Hands every gathered row to the OS; returns the file's size in bytes.
  std::uintmax_t flush();
  bool is_open() const { return fd_ >= 0; }
  const std::filesystem::path& file() const { return file_; }

 private:
  void write_out();
  std::filesystem::path file_;
  int fd_ = -1;
  std::string pending_;
  std::uintmax_t size_ = 0;  // bytes handed to the OS
  double max_delay_;
  double last_write_ = 0.0;
};

}  // namespace rub
