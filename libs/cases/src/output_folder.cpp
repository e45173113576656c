#include "rub/cases/output_folder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>

#include "rub/model/error.hpp"

namespace rub {
namespace {

namespace fs = std::filesystem;

std::string errno_text(int err) { return std::strerror(err); }

std::string host_name() {
  char buf[256] = {};
  if (gethostname(buf, sizeof(buf) - 1) != 0) return "unknown";
  return buf;
}

double wall_seconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// Writes all of `data` to fd at its current position; false on failure (errno set).
bool write_all(int fd, const char* data, size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

// The lock file's one line: "rubtm pid=123 host=h started=2024-01-01T00:00:00Z".
struct Holder {
  std::string program, host, started;
  long pid = 0;
  bool parsed = false;
  std::string describe() const {
    if (!parsed) return "another run (its lock file cannot be read)";
    return program + " (pid " + std::to_string(pid) + " on host " + host + ", started " + started +
           ")";
  }
};

Holder parse_holder(const std::string& text) {
  Holder h;
  const auto field = [&](const char* key) -> std::string {
    const auto at = text.find(key);
    if (at == std::string::npos) return {};
    const auto start = at + std::strlen(key);
    const auto end = text.find_first_of(" \n", start);
    return text.substr(start, end == std::string::npos ? std::string::npos : end - start);
  };
  const auto space = text.find(' ');
  if (space == std::string::npos) return h;
  h.program = text.substr(0, space);
  h.host = field("host=");
  h.started = field("started=");
  const std::string pid = field("pid=");
  try {
    h.pid = std::stol(pid);
  } catch (...) {
    return h;
  }
  h.parsed = h.pid > 0 && !h.host.empty();
  return h;
}

std::string read_fd(int fd) {
  std::string text;
  char buf[512];
  off_t at = 0;
  while (text.size() < 4096) {
    const ssize_t n = ::pread(fd, buf, sizeof(buf), at);
    if (n <= 0) break;
    text.append(buf, static_cast<size_t>(n));
    at += n;
  }
  return text;
}

bool process_alive(long pid) { return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM; }

// Temporaries of write_file_atomically are ".NAME.PID.tmp"; the pid, or 0.
long temporary_pid(const std::string& name) {
  if (name.size() < 7 || name[0] != '.' || name.compare(name.size() - 4, 4, ".tmp") != 0) return 0;
  const std::string stem = name.substr(0, name.size() - 4);
  const auto dot = stem.rfind('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == stem.size()) return 0;
  long pid = 0;
  for (size_t i = dot + 1; i < stem.size(); ++i) {
    if (stem[i] < '0' || stem[i] > '9' || pid > 100000000) return 0;
    pid = pid * 10 + (stem[i] - '0');
  }
  return pid;
}

// Removes the temporaries of dead runs in dir and its immediate subfolders.
void remove_dead_temporaries(const fs::path& dir) {
  std::error_code ec;
  const auto sweep = [&](const fs::path& folder) {
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
      const long pid = temporary_pid(it->path().filename().string());
      if (pid > 0 && pid != getpid() && !process_alive(pid) && it->is_regular_file(ec))
        fs::remove(it->path(), ec);
    }
  };
  sweep(dir);
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_directory(ec) && !it->is_symlink(ec)) sweep(it->path());
}

}  // namespace

OutputLock::OutputLock(const fs::path& dir, std::string_view program) : file_(dir / kFileName) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw InputError(dir.string() + ": cannot create the output folder" +
                     (ec ? " (" + ec.message() + ")" : std::string()));
  const std::string me = std::string(program) + " pid=" + std::to_string(getpid()) +
                         " host=" + host_name() + " started=" + utc_now() + "\n";
  for (int attempt = 0; attempt < 20; ++attempt) {
    const int fd = ::open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
      throw InputError(file_.string() + ": cannot create the lock file (" + errno_text(errno) +
                       ")");
    const std::string before = read_fd(fd);
    const Holder holder = parse_holder(before);
    bool stale_by_pid = false;
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      if (err == EWOULDBLOCK || err == EINTR) {
        const Holder now = parse_holder(read_fd(fd));  // it may have been written meanwhile
        ::close(fd);
        throw FolderInUse(dir.string() + ": in use by " + now.describe() +
                         ": one run per output folder; wait for it to finish, stop it, or "
                         "choose another folder (-o DIR)");
      }
      // No flock on this file system: judge by the pid.
      if (holder.parsed && !(holder.host == host_name() && !process_alive(holder.pid)) &&
          holder.pid != getpid()) {
        ::close(fd);
        throw FolderInUse(dir.string() + ": in use by " + holder.describe() +
                         " (this file system has no flock: if that run is dead, remove " +
                         file_.string() + ")");
      }
      stale_by_pid = holder.parsed;
    }
    // The path must still name the file we locked (a run that finished removes it).
    struct stat a {
    }, b{};
    if (::fstat(fd, &a) != 0 || ::stat(file_.c_str(), &b) != 0 || a.st_ino != b.st_ino ||
        a.st_dev != b.st_dev) {
      ::close(fd);
      continue;
    }
    if (!before.empty() || stale_by_pid)
      note_ = "took over the stale lock of " + holder.describe() + ", which is no longer running";
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, me.data(), me.size(), 0) < 0) {
      const int err = errno;
      ::close(fd);
      throw InputError(file_.string() + ": cannot write the lock file (" + errno_text(err) + ")");
    }
    fd_ = fd;
    remove_dead_temporaries(dir);
    return;
  }
  throw InputError(file_.string() +
                   ": the lock file keeps changing: another run is starting there");
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  ::unlink(file_.c_str());  // while still locked: a run that opened it sees it gone and retries
  ::close(fd_);
}

void write_file_atomically(const fs::path& file, std::string_view content, bool durable) {
  std::string name(
      1, '.');  // ".NAME.PID.tmp" (built stepwise: GCC 12's -Wrestrict misfires on "." + s)
  name += file.filename().string();
  name += '.';
  name += std::to_string(getpid());
  name += ".tmp";
  const fs::path tmp = file.parent_path() / name;
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(file.string() + ": cannot write (" + errno_text(errno) + ")");
  bool ok = write_all(fd, content.data(), content.size());
  int err = errno;
  if (ok && durable && ::fsync(fd) != 0) {
    ok = false;
    err = errno;
  }
  if (::close(fd) != 0 && ok) {
    ok = false;
    err = errno;
  }
  if (ok && ::rename(tmp.c_str(), file.c_str()) != 0) {
    ok = false;
    err = errno;
  }
  if (!ok) {
    ::unlink(tmp.c_str());
    throw InputError(file.string() + ": cannot write (" + errno_text(err) + ")");
  }
}

RowFile::~RowFile() {
  if (fd_ < 0) return;
  try {
    flush();
  } catch (...) {
  }
  ::close(fd_);
}

void RowFile::create(const fs::path& file, std::string_view header) {
  if (fd_ >= 0) ::close(fd_);
  file_ = file;
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(file.string() + ": cannot write (" + errno_text(errno) + ")");
  size_ = 0;
  pending_.clear();
  add_row(header);
  flush();
}

void RowFile::resume(const fs::path& file, std::uintmax_t bytes) {
  if (fd_ >= 0) ::close(fd_);
  file_ = file;
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  if (ec || size < bytes)
    throw InputError(file.string() + ": shorter than the checkpoint says (" +
                     std::to_string(bytes) + " bytes): cannot restart");
  fd_ = ::open(file.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd_ < 0 || ::ftruncate(fd_, static_cast<off_t>(bytes)) != 0 ||
      ::lseek(fd_, static_cast<off_t>(bytes), SEEK_SET) < 0)
    throw InputError(file.string() + ": cannot append (" + errno_text(errno) + ")");
  size_ = bytes;
  pending_.clear();
  last_write_ = wall_seconds();
}

void RowFile::add_row(std::string_view row) {
  pending_.append(row);
  pending_ += '\n';
  if (pending_.size() >= 65536 || wall_seconds() - last_write_ > max_delay_) write_out();
}

void RowFile::write_out() {
  last_write_ = wall_seconds();
  if (pending_.empty() || fd_ < 0) return;
  if (!write_all(fd_, pending_.data(), pending_.size())) {
    const int err = errno;
    // Leave whole rows only: cut off whatever part of the rows made it out.
    if (::ftruncate(fd_, static_cast<off_t>(size_)) == 0)
      ::lseek(fd_, static_cast<off_t>(size_), SEEK_SET);
    throw InputError(file_.string() + ": cannot write (" + errno_text(err) + ")");
  }
  size_ += pending_.size();
  pending_.clear();
}

std::uintmax_t RowFile::flush() {
  write_out();
  return size_;
}

}  // namespace rub
