// Resource bounds (issue 15, item 4): inputs that declare or are huge end in a
// clear error and exit 2 before any large allocation, never an out-of-memory
// kill. Each case runs the rubtm (or rubhb) executable under an address-space
// limit of 1 GiB (RLIMIT_AS, set in the child), so an allocation of the size the
// input asks for would fail the run instead of passing unnoticed. Files that
// only need to be large are sparse (a hole: no disk is used); headers lie.
#include <doctest/doctest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "scratch.hpp"
#include "spawn.hpp"

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  return rub::test::scratch_dir("rub_test_bounds_", name);
}

using rub::test::slurp;

// A 1 GiB address-space limit for the children (restored after), unless a
// sanitizer owns the address space (it reserves terabytes of shadow memory).
struct MemoryLimit {
  rlimit old{};
  MemoryLimit() {
#if !defined(RUB_SANITIZED)
    getrlimit(RLIMIT_AS, &old);
    rlimit r = old;
    r.rlim_cur = std::uint64_t(1) << 30;
    REQUIRE(setrlimit(RLIMIT_AS, &r) == 0);
#endif
  }
  ~MemoryLimit() {
#if !defined(RUB_SANITIZED)
    setrlimit(RLIMIT_AS, &old);
#endif
  }
};

// Runs rubtm or rubhb with args; checks exit 2 and that the message holds `what`.
void refused(const char* program, const std::vector<std::string>& args, const fs::path& dir,
             const std::string& what) {
  const fs::path said = dir / "said.txt";
  int code = 0;
  {
    const MemoryLimit limit;
    code = rub::test::run(program, args, said);
  }
  const std::string text = slurp(said);
  MESSAGE(text);
  CHECK(code == 2);
  CHECK(text.find(what) != std::string::npos);
}

const char* const kModel = R"([model]
mass = "M.mtx"
stiffness = "K.mtx"
dofs = "dofs.csv"
[speed]
omega = 10.0
[timedomain]
duration = 0.01
)";

void write_model(const fs::path& d, const std::string& stiffness_header) {
  std::ofstream(d / "M.mtx") << "%%MatrixMarket matrix coordinate real symmetric\n2 2 2\n1 1 1.0\n"
                                "2 2 1.0\n";
  std::ofstream(d / "K.mtx") << stiffness_header;
  std::ofstream(d / "dofs.csv") << "index,node,component,partition\n1,a,x,rotor\n2,a,y,rotor\n";
  std::ofstream(d / "case.toml") << kModel;
}

void sparse_file(const fs::path& p, std::uintmax_t bytes, const std::string& start) {
  std::ofstream(p, std::ios::binary) << start;
  fs::resize_file(p, bytes);
}

}  // namespace

TEST_CASE("a matrix header declaring 10^9 rows is refused before any allocation") {
  const fs::path d = scratch("mtx");
  write_model(d,
              "%%MatrixMarket matrix coordinate real symmetric\n1000000000 1000000000 1\n"
              "1 1 1.0\n");
  refused(RUB_RUBTM, {(d / "case.toml").string(), "--check"}, d,
          "K.mtx:2: rows = 1000000000: must be 1..1000000");
  // An array file declaring 10^9 x 1 values, holding one.
  write_model(d, "%%MatrixMarket matrix array real general\n1000000000 1\n1.0\n");
  refused(RUB_RUBTM, {(d / "case.toml").string(), "--check"}, d, "rows = 1000000000");
  // A coordinate file declaring 10^6 x 10^6 with 10^12 entries, holding one.
  write_model(d,
              "%%MatrixMarket matrix coordinate real general\n1000000 1000000 1000000000000\n"
              "1 1 1.0\n");
  refused(RUB_RUBTM, {(d / "case.toml").string(), "--check"}, d,
          "the file ends after 1 of the 1000000000000 entries");
  // OUTPUT4 ASCII with a header of 10^8 - 1 rows (the most its 8 columns hold).
  write_model(d, "");
  std::ofstream(d / "K.op4") << "       299999999       6       2KAA     1P,3E23.16\n";
  std::string text = kModel;
  text.replace(text.find("K.mtx"), 5, "K.op4");
  std::ofstream(d / "case.toml") << text;
  refused(RUB_RUBTM, {(d / "case.toml").string(), "--check"}, d,
          "NROW = 99999999: must be 1..1000000");
}

TEST_CASE("a TOML array of 10^8 elements is refused by the case-file size bound") {
  const fs::path d = scratch("toml");
  {
    std::ofstream out(d / "case.toml", std::ios::binary);
    out << "[model]\nmass = [";
    const std::string chunk = [] {
      std::string c;
      for (int i = 0; i < 1000; ++i) c += "0,";
      return c;
    }();
    for (int i = 0; i < 100000; ++i) out << chunk;  // 10^8 elements, 200 MB
    out << "0]\n";
  }
  REQUIRE(fs::file_size(d / "case.toml") > 200000000);
  refused(RUB_RUBTM, {(d / "case.toml").string(), "--check"}, d,
          "the case file is 190.7 MiB, more than rub reads from one (16.0 MiB)");
  fs::remove(d / "case.toml");
}

TEST_CASE("table files of 10 GB (sparse) are refused before reading; so are pipes") {
  const fs::path d = scratch("table");
  write_model(d, "%%MatrixMarket matrix coordinate real symmetric\n2 2 2\n1 1 1.0\n2 2 1.0\n");
  const std::uintmax_t ten_gb = 10ull * 1000 * 1000 * 1000;
  // A speed table.
  sparse_file(d / "speed.csv", ten_gb, "t,omega\n0,1\n1,2\n");
  std::string text = kModel;
  text.replace(text.find("omega = 10.0"), 12, "schedule = \"table\"\nfile = \"speed.csv\"");
  std::ofstream(d / "case.toml") << text;
  refused(RUB_RUBTM, {(d / "case.toml").string(), "--check"}, d,
          "speed.csv: the table file is 9.3 GiB, more than rub reads from one (256.0 MiB)");
  fs::remove(d / "speed.csv");
  // A DOF map and a matrix file.
  write_model(d, "%%MatrixMarket matrix coordinate real symmetric\n2 2 2\n1 1 1.0\n2 2 1.0\n");
  sparse_file(d / "dofs.csv", ten_gb, "index,node,component,partition\n");
  refused(RUB_RUBTM, {(d / "case.toml").string(), "--check"}, d, "the DOF-map CSV is 9.3 GiB");
  fs::remove(d / "dofs.csv");
  write_model(d, "");
  sparse_file(d / "K.mtx", ten_gb, "%%MatrixMarket matrix coordinate real symmetric\n");
  refused(RUB_RUBTM, {(d / "case.toml").string(), "--check"}, d,
          "the matrix file is 9.3 GiB, more than rub reads from one (4.0 GiB)");
  fs::remove(d / "K.mtx");
  // A FIFO where a matrix file should be would block forever.
  write_model(d, "");
  fs::remove(d / "K.mtx");
  REQUIRE(mkfifo((d / "K.mtx").c_str(), 0644) == 0);
  refused(RUB_RUBTM, {(d / "case.toml").string(), "--check"}, d, "is not a regular file");
  fs::remove(d / "K.mtx");
}

TEST_CASE("a point file with a million harmonics, or one that lies about H, is refused") {
  const fs::path d = scratch("point");
  std::ofstream(d / "case.toml") << R"([model]
mass = [[1.0, 0.0], [0.0, 1.0]]
stiffness = [[1.0, 0.0], [0.0, 1.0]]
dofs = ["a.x", "a.y"]
[speed]
omega = 1.0
[timedomain]
duration = 0.01
)";
  std::ofstream(d / "million.toml") << "omega = 1.0\nharmonics = 1000000\n[coefficients]\n"
                                       "\"a.x\" = [0.0]\n\"a.y\" = [0.0]\n";
  refused(RUB_RUBTM,
          {(d / "case.toml").string(), "--check", "--seed", (d / "million.toml").string()}, d,
          "harmonics = 1000000: must be in [0, 4096]");
  // H = 4096 declared, with 10^5 labels of no numbers: the rows are checked
  // before the 10^5 x 8193 matrix (6.5 GB) would be allocated.
  {
    std::ofstream out(d / "liar.toml");
    out << "omega = 1.0\nharmonics = 4096\n[coefficients]\n";
    for (int i = 0; i < 100000; ++i) out << "\"n" << i << ".x\" = []\n";
  }
  refused(RUB_RUBTM, {(d / "case.toml").string(), "--check", "--seed", (d / "liar.toml").string()},
          d, "has 0 numbers; expected 2H + 1 = 8193");
}

TEST_CASE("case keys that would size large arrays are bounded when the case is checked") {
  const fs::path d = scratch("keys");
  std::ofstream(d / "case.toml") << R"([model]
mass = [[1.0]]
stiffness = [[1.0]]
dofs = ["q1"]
[speed]
omega = 1.0
[[element]]
type = "cubic_spring"
dof = "q1"
k3 = 1.0
[timedomain]
duration = 1.0e6
[harmonic]
harmonics = 3
[output]
interval = 1.0e-3
channels = ["q1"]
fft_channels = ["q1"]
)";
  // 10^9 history rows in the fft window (8 GB per channel when fft.csv is made).
  refused(RUB_RUBTM, {(d / "case.toml").string(), "--check"}, d,
          "the fft window [fft_start, fft_end] holds more than 2^26");
  // 10^9 AFT samples per period.
  refused(RUB_RUBHB,
          {(d / "case.toml").string(), "--check", "--set", "harmonic.samples=1000000000"}, d,
          "samples = 1000000000: must be <= 1048576");
}

TEST_CASE("a checkpoint whose header lies about its size is refused by --restart") {
  const fs::path d = scratch("checkpoint");
  std::ofstream(d / "case.toml") << R"([model]
mass = [[1.0]]
stiffness = [[1.0]]
dofs = ["q1"]
[speed]
omega = 1.0
[timedomain]
duration = 0.5
dt_max = 0.01
)";
  REQUIRE(rub::test::run(RUB_RUBTM, {(d / "case.toml").string(), "-o", (d / "out").string()},
                         d / "said.txt") == 0);
  std::string ck = slurp(d / "out/checkpoint.bin");
  REQUIRE(ck.size() > 40);
  const std::int64_t huge = std::int64_t(1) << 34;  // 2^34 values: 128 GiB
  ck.replace(24, 8, reinterpret_cast<const char*>(&huge), 8);
  std::ofstream(d / "out/checkpoint.bin", std::ios::binary) << ck;
  refused(RUB_RUBTM, {(d / "case.toml").string(), "--restart", (d / "out").string()}, d,
          "declares 17179869184 state values");
}
