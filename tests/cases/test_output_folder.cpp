// rub/cases/output_folder.hpp: one run per output folder (a live holder refuses
// a second run and is named; a dead one's lock is taken over with a note),
// atomic whole-file writes that a concurrent reader never sees half-done, and
// append-only tables that only ever hold whole rows.
#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "rub/cases/output_folder.hpp"
#include "rub/model/error.hpp"
#include "scratch.hpp"

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  return rub::test::scratch_dir("rub_test_output_", name);
}

using rub::test::slurp;

std::string refusal(const fs::path& dir, const char* program) {
  try {
    rub::OutputLock again(dir, program);
  } catch (const rub::InputError& e) {
    return e.what();
  }
  return "";
}

// Forks a child that takes the lock on dir, then either waits for a byte on
// `hold` (when not -1) or dies at once without releasing anything.
pid_t child_holding(const fs::path& dir, int ready_fd, int hold_fd) {
  const pid_t pid = fork();
  if (pid == 0) {
    try {
      rub::OutputLock lock(dir, "child");
      char c = 1;
      if (write(ready_fd, &c, 1) != 1) _exit(3);
      if (hold_fd >= 0 && read(hold_fd, &c, 1) < 0) _exit(4);
      _exit(0);  // no destructors: the lock file stays, as after kill -9
    } catch (...) {
      _exit(2);
    }
  }
  return pid;
}

}  // namespace

TEST_CASE("OutputLock: a second run into a folder is refused and told who holds it") {
  const fs::path d = scratch("second");
  {
    rub::OutputLock lock(d / "out", "rubtm");
    CHECK(lock.note().empty());
    CHECK(fs::exists(d / "out" / rub::OutputLock::kFileName));
    const std::string text = slurp(lock.file());
    CHECK(text.find("rubtm pid=" + std::to_string(getpid())) == 0);
    CHECK(text.find("host=") != std::string::npos);
    const std::string why = refusal(d / "out", "rubhb");
    CHECK(why.find("in use by rubtm (pid " + std::to_string(getpid()) + " on host ") !=
          std::string::npos);
    CHECK(why.find("one run per output folder") != std::string::npos);
  }
  // Released: the file is gone and the next run takes the folder without a note.
  CHECK_FALSE(fs::exists(d / "out" / rub::OutputLock::kFileName));
  rub::OutputLock next(d / "out", "rubhb");
  CHECK(next.note().empty());
}

TEST_CASE("OutputLock: a live run in another process holds; a dead one's lock is taken over") {
  const fs::path d = scratch("processes");
  int ready[2], hold[2];
  REQUIRE(pipe(ready) == 0);
  REQUIRE(pipe(hold) == 0);
  const pid_t live = child_holding(d, ready[1], hold[0]);
  char c = 0;
  REQUIRE(read(ready[0], &c, 1) == 1);
  const std::string why = refusal(d, "rubtm");
  CHECK(why.find("in use by child (pid " + std::to_string(live)) != std::string::npos);
  // The holder dies without cleaning up: its lock file is left behind, stale.
  REQUIRE(write(hold[1], &c, 1) == 1);
  int status = 0;
  REQUIRE(waitpid(live, &status, 0) == live);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  REQUIRE(slurp(d / rub::OutputLock::kFileName).find("pid=" + std::to_string(live)) !=
          std::string::npos);
  // A dead run's temporary is swept; a live process's (ours) is left alone.
  std::ofstream(d / (".summary.json." + std::to_string(live) + ".tmp")) << "{";
  std::ofstream(d / (".summary.json." + std::to_string(getpid()) + ".tmp")) << "{";
  {
    rub::OutputLock lock(d, "rubtm");
    CHECK(lock.note().find("took over the stale lock of child (pid " + std::to_string(live)) == 0);
    CHECK(lock.note().find("no longer running") != std::string::npos);
    CHECK(slurp(lock.file()).find("rubtm pid=" + std::to_string(getpid())) == 0);
    CHECK_FALSE(fs::exists(d / (".summary.json." + std::to_string(live) + ".tmp")));
    CHECK(fs::exists(d / (".summary.json." + std::to_string(getpid()) + ".tmp")));
  }
  for (int fd : {ready[0], ready[1], hold[0], hold[1]}) close(fd);
}

TEST_CASE("OutputLock: a folder that cannot be made is an InputError naming it") {
  const fs::path d = scratch("bad");
  std::ofstream(d / "file") << "x";
  CHECK_THROWS_WITH_AS(rub::OutputLock(d / "file" / "out", "rubtm"),
                       doctest::Contains("cannot create the output folder"), rub::InputError);
}

TEST_CASE("write_file_atomically: a concurrent reader sees the old or the new file, whole") {
  const fs::path d = scratch("atomic");
  const fs::path f = d / "summary.json";
  // Two contents of different lengths, each longer than a page.
  const std::string a = "{\n" + std::string(9000, 'a') + "\n}\n";
  const std::string b = "{\n" + std::string(5000, 'b') + "\n}\n";
  rub::write_file_atomically(f, a);
  std::atomic<bool> done{false};
  long reads = 0, torn = 0;
  std::thread reader([&] {
    while (!done) {
      const std::string s = slurp(f);
      ++reads;
      if (s != a && s != b) ++torn;
    }
  });
  for (int i = 0; i < 2000; ++i) rub::write_file_atomically(f, i % 2 ? a : b, i % 500 == 0);
  done = true;
  reader.join();
  MESSAGE(reads << " reads during 2000 rewrites");
  CHECK(reads > 0);
  CHECK(torn == 0);
  CHECK(slurp(f) == a);
  long left = 0;
  for (const auto& e : fs::directory_iterator(d)) left += e.path().filename() != "summary.json";
  CHECK(left == 0);  // no temporary left behind
  // AtomicFile: nothing happens without commit().
  {
    rub::AtomicFile g(f);
    g.stream() << "half";
  }
  CHECK(slurp(f) == a);
  CHECK_THROWS_WITH_AS(rub::write_file_atomically(d / "no" / "such" / "x.json", a),
                       doctest::Contains("x.json: cannot write"), rub::InputError);
}

TEST_CASE("RowFile: the file only ever holds the header and whole rows; resume cuts back") {
  const fs::path d = scratch("rows");
  const fs::path f = d / "history.csv";
  std::uintmax_t after_ten = 0;
  {
    rub::RowFile rows(0.0);  // hand every row to the OS at once
    rows.create(f, "t,x");
    CHECK(slurp(f) == "t,x\n");
    for (int k = 0; k < 100; ++k) {
      rows.add_row(std::to_string(k) + "," + std::string(static_cast<size_t>(k * 37), '7'));
      const std::string s = slurp(f);
      REQUIRE(s.back() == '\n');
      CHECK(std::count(s.begin(), s.end(), '\n') == k + 2);
      if (k == 9) after_ten = rows.flush();
    }
  }
  CHECK(after_ten == fs::file_size(f) - [&] {
    std::uintmax_t n = 0;
    for (int k = 10; k < 100; ++k) n += std::to_string(k).size() + 2 + k * 37;
    return n;
  }());
  {
    // Buffered (the default delay): rows wait, but never as a part of a row.
    rub::RowFile rows;
    rows.resume(f, after_ten);
    CHECK(fs::file_size(f) == after_ten);
    for (int k = 10; k < 3000; ++k) {
      rows.add_row(std::to_string(k) + ",x");
      const std::string s = slurp(f);
      REQUIRE(s.back() == '\n');
    }
    const std::uintmax_t written = rows.flush();
    CHECK(written == fs::file_size(f));
  }
  std::istringstream in(slurp(f));
  std::string line;
  std::getline(in, line);
  CHECK(line == "t,x");
  for (int k = 0; std::getline(in, line); ++k) REQUIRE(line.rfind(std::to_string(k) + ",", 0) == 0);
  rub::RowFile other;
  CHECK_THROWS_WITH_AS(other.resume(f, fs::file_size(f) + 1),
                       doctest::Contains("shorter than the checkpoint says"), rub::InputError);
}
