#pragma once
// The command line shared by rubtm and rubhb (Boost.Program_options): parse the
// arguments, load and check the case, run the job, return the exit status.
// The apps' main() only calls run_cli().
//
// Exit status (DESIGN.md): 0 done, 1 the analysis failed (or is not available),
// 2 bad input (the message names the file, line and key), 130 interrupted by
// SIGINT/SIGTERM (rubtm; the output folder holds a checkpoint for --restart).

namespace rub {

enum class App { rubtm, rubhb };

int run_cli(App app, int argc, const char* const* argv);

}  // namespace rub
