// rubcms: writing and running CalculiX matrix-storage jobs (ccx_run.hpp).
#include "ccx_run.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "rub/model/error.hpp"
#include "rub/model/stopwatch.hpp"

namespace rub::cms {
namespace {

constexpr const char* kAllNodes = "RUBCMS_NODES";

std::string number(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// The job deck: the model lines with the top-level includes pointing at links in
// the job folder, then the steps.
void write_deck(const CalculixDeck& deck, const CcxJob& job) {
  namespace fs = std::filesystem;
  std::vector<std::string> lines = deck.model_lines;
  int k = 0;
  for (const CalculixInclude& inc : deck.includes) {
    fs::path link;
    if (inc.line > 0) {
      // Top level: a short link name, and the line rewritten to it (ccx reads 132 columns).
      link = "include" + std::to_string(++k) + inc.resolved.extension().string();
      lines[static_cast<size_t>(inc.line - 1)] = "*INCLUDE, INPUT=" + link.string();
    } else {
      // Nested: ccx opens it as written, relative to its working directory.
      const fs::path written(inc.written);
      if (written.is_absolute()) continue;
      for (const auto& part : written)
        if (part == "..")
          throw InputError(deck.path.string() + ": the nested *INCLUDE, INPUT=" + inc.written +
                           " climbs out of the deck's folder ('..'): rubcms cannot run it from a job "
                           "folder; give the path from the deck's folder without '..' or an absolute one");
      link = written;
    }
    const fs::path at = job.folder / link;
    if (at.has_parent_path()) fs::create_directories(at.parent_path());
    std::error_code ignored;
    fs::remove(at, ignored);
    fs::create_symlink(inc.resolved, at);
  }
  std::ofstream out(job.folder / (job.name + ".inp"));
  if (!out) throw InputError((job.folder / (job.name + ".inp")).string() + ": cannot be written");
  out << "** written by rubcms from " << deck.path.string() << "\n";
  for (const std::string& l : lines) out << l << "\n";
  if (!job.coordinates.empty()) {
    out << "** rubcms: the nodes moved (a later *NODE overrides the coordinates)\n*NODE\n";
    char buf[128];
    for (const auto& [id, x] : job.coordinates) {
      // ccx reads at most 20 characters a field: 13 digits.
      std::snprintf(buf, sizeof buf, "%lld, %.13g, %.13g, %.13g\n", id, x(0), x(1), x(2));
      out << buf;
    }
  }
  if (job.prestress) {
    const Centrifugal& c = *job.prestress;
    out << "*NSET, NSET=" << kAllNodes << "\n";
    int k = 0;
    for (const auto& node : deck.nodes) out << node.first << (++k % 16 ? ", " : ",\n");
    if (k % 16) out << "\n";
    out << "** prestress: centrifugal load at " << number(c.omega) << " rad/s, large deformation\n";
    out << "*STEP, NLGEOM, INC=1000\n*STATIC\n0.25, 1.\n*NODE PRINT, NSET=" << kAllNodes << "\nU\n*DLOAD\n";
    for (const std::string& e : c.elsets) {
      out << e << ", CENTRIF, " << number(c.omega * c.omega);
      for (double a : c.axis) out << ", " << number(a);
      out << "\n";
    }
    out << "*END STEP\n*STEP, PERTURBATION\n";
  } else {
    out << "*STEP\n";
  }
  out << "*FREQUENCY, SOLVER=MATRIXSTORAGE\n*END STEP\n";
  if (!out) throw InputError((job.folder / (job.name + ".inp")).string() + ": writing failed");
}

// Runs `ccx -i name` in `folder` with stdout and stderr to `log`; the exit status
// and the child's resource use.
int run_ccx(const std::string& ccx, const std::filesystem::path& folder, const std::string& name,
            const std::filesystem::path& log, rusage* usage) {
  const pid_t pid = fork();
  if (pid < 0) throw InputError("cannot start " + ccx + " (fork failed)");
  if (pid == 0) {
    if (chdir(folder.c_str()) != 0) _exit(126);
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) _exit(126);
    dup2(fd, 1);
    dup2(fd, 2);
    close(fd);
    execlp(ccx.c_str(), ccx.c_str(), "-i", name.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  while (wait4(pid, &status, 0, usage) < 0) {
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

// The last "displacements" block of a .dat file: node -> (ux, uy, uz).
std::map<long long, Eigen::Vector3d> last_displacements(const std::filesystem::path& dat) {
  std::ifstream in(dat);
  std::map<long long, Eigen::Vector3d> u;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.find("displacements") != std::string::npos) {
      u.clear();
      inside = true;
      continue;
    }
    if (!inside) continue;
    std::istringstream fields(line);
    long long id = 0;
    Eigen::Vector3d x;
    if (fields >> id >> x(0) >> x(1) >> x(2)) {
      u[id] = x;
    } else if (!u.empty()) {
      inside = false;
    }
  }
  return u;
}

}  // namespace

CcxRun run_matrix_storage(const CalculixDeck& deck, const CcxJob& job) {
  namespace fs = std::filesystem;
  CcxJob here = job;
  fs::create_directories(here.folder);
  here.folder = fs::absolute(here.folder);  // the child changes into it before opening the log
  write_deck(deck, here);
  const fs::path log = here.folder / (here.name + ".log");
  const auto t0 = std::chrono::steady_clock::now();
  rusage usage{};
  const int status = run_ccx(here.ccx, here.folder, here.name, log, &usage);
  CcxRun run;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.cpu_seconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                    1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  run.peak_rss_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;
  if (status == 127)
    throw InputError("'" + job.ccx + "' could not be run: is CalculiX installed "
                     "(Debian: apt-get install calculix-ccx) and on PATH, or give --ccx PATH?");
  // The *ERROR lines and the few lines that continue each.
  std::ifstream in(log);
  std::string line, errors;
  int lines = 0, continuation = 0;
  while (std::getline(in, line) && lines < 12) {
    const bool error = line.find("*ERROR") != std::string::npos;
    if (error) continuation = 3;
    if (error || (continuation > 0 && line.find_first_not_of(' ') != std::string::npos)) {
      errors += "\n  " + line.substr(line.find_first_not_of(' '));
      ++lines;
      if (!error) --continuation;
    } else {
      continuation = 0;
    }
  }
  const fs::path sti = here.folder / (here.name + ".sti");
  if (status != 0 || !errors.empty() || !fs::exists(sti)) {
    std::string what = "ccx failed on " + deck.path.string() + " (exit " + std::to_string(status) + ")";
    what += errors.empty() ? std::string(": it wrote no matrices") : std::string(":") + errors;
    what += "\n  the whole log: " + log.string();
    throw InputError(what);
  }
  if (here.prestress) {
    run.displacements = last_displacements(here.folder / (here.name + ".dat"));
    if (run.displacements.empty())
      throw InputError("ccx wrote no static displacements for the prestressed job (" +
                       (here.folder / (here.name + ".dat")).string() + ")");
  }
  const Stopwatch watch;
  run.matrices = read_calculix_matrices(here.folder / here.name);
  watch.stop(&run.read_seconds, &run.read_cpu_seconds);
  return run;
}

}  // namespace rub::cms
