#pragma once
// Starting the rubtm / rubhb / rubcms executables from tests: spawn() with
// stdout and stderr into a file (or each into its own), wait_for() its exit
// code (minus the signal number when a signal ended it), run() both, and
// run_captured() for the text of both streams.
#include <doctest/doctest.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "scratch.hpp"

extern char** environ;

namespace rub::test {

// stdout into out_file, stderr into err_file (empty: into out_file too).
inline pid_t spawn(const std::string& program, const std::vector<std::string>& args,
                   const std::filesystem::path& out_file, const std::filesystem::path& err_file = {}) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (err_file.empty())
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  else
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_file.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> all = {program};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& x : all) argv.push_back(x.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  REQUIRE(posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ) == 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

// Exit code, or minus the signal for a process killed by a signal.
inline int wait_for(pid_t pid) {
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  if (WIFSIGNALED(status)) return -WTERMSIG(status);
  REQUIRE(WIFEXITED(status));
  return WEXITSTATUS(status);
}

inline int run(const std::string& program, const std::vector<std::string>& args,
               const std::filesystem::path& out_file) {
  return wait_for(spawn(program, args, out_file));
}

// An exit status and what the program wrote on stdout and stderr.
struct Run {
  int code = -1;
  std::string out, err;
};

// Runs `program` to its end with stdout and stderr in dir/out and dir/err; a
// program ended by a signal fails the test.
inline Run run_captured(const std::string& program, const std::vector<std::string>& args,
                        const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const int code = wait_for(spawn(program, args, dir / "out", dir / "err"));
  REQUIRE(code >= 0);
  return {code, slurp(dir / "out"), slurp(dir / "err")};
}

}  // namespace rub::test
