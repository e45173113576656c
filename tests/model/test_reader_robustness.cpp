// Every reader, fed every truncation and many single-byte corruptions of the
// test files, returns a matrix or throws InputError: nothing else escapes and
// nothing crashes (run under the sanitizers with RUB_SANITIZE=ON).
#include <doctest/doctest.h>

#include <functional>

#include "../../libs/model/src/text_input.hpp"
#include "model_test_support.hpp"
#include "rub/model/readers.hpp"

using namespace rub;

namespace {

struct Outcome {
  int ok = 0;
  int input_errors = 0;
  int other = 0;
  std::string first_other;
};

void attempt(const std::function<void()>& read, Outcome* out) {
  try {
    read();
    ++out->ok;
  } catch (const InputError&) {
    ++out->input_errors;
  } catch (const std::exception& e) {
    if (out->other++ == 0) out->first_other = e.what();
  }
}

void hammer(const std::string& file,
            const std::function<void(const std::filesystem::path&)>& read) {
  const std::string bytes = detail::read_bytes(test::data_dir() / file);
  // Thousands of small files: in memory (tmpfs) where there is one.
  const std::filesystem::path shm = "/dev/shm";
  const auto dir = std::filesystem::is_directory(shm) ? shm : test::scratch_dir();
  const auto path = dir / ("rub_mangled_" + std::to_string(::getpid()) + "_" + file);
  auto run = [&](const std::string& text, Outcome* out) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
    attempt([&] { read(path); }, out);
  };
  Outcome truncated, corrupted;
  for (size_t n = 0; n < bytes.size(); ++n) run(bytes.substr(0, n), &truncated);
  const std::string replacements = std::string("9-+. \n*,xDE\t\x7f\xff", 14) + std::string(1, '\0');
  for (size_t i = 0; i < bytes.size(); i += 5)
    for (char c : replacements) {
      std::string mangled = bytes;
      mangled[i] = c;
      run(mangled, &corrupted);
    }
  MESSAGE(file << ": truncated " << truncated.ok << " ok / " << truncated.input_errors
               << " InputError; corrupted " << corrupted.ok << " ok / " << corrupted.input_errors
               << " InputError; other exceptions: " << truncated.other + corrupted.other << " "
               << truncated.first_other << corrupted.first_other);
  std::filesystem::remove(path);
  CHECK(truncated.other == 0);
  CHECK(corrupted.other == 0);
  CHECK(truncated.input_errors > 0);
  CHECK(corrupted.input_errors > 0);
}

}  // namespace

TEST_CASE("truncated and corrupted files give a matrix or an InputError") {
  hammer("chain4_k.mtx", [](const auto& p) { read_matrix_market(p); });
  hammer("chain4_m.mtx", [](const auto& p) { read_matrix_market(p); });
  hammer("chain4_dofs.csv", [](const auto& p) { read_dof_csv(p); });
  hammer("chain4.pch", [](const auto& p) { read_dmig(p, "KAAX"); });
  hammer("chain4.pch", [](const auto& p) { read_dmig(p, "MAAX"); });
  hammer("chain4_large.pch", [](const auto& p) { read_dmig(p, "KAAX"); });
  hammer("chain4.op4", [](const auto& p) { read_op4(p, "MAA"); });
  hammer("chain4_sparse.op4", [](const auto& p) { read_op4(p, "MAA"); });
  hammer("chain4_sparse.op4", [](const auto& p) { read_op4(p, "KAA"); });
  hammer("chain4_bin.op4", [](const auto& p) { read_op4(p, "MAA"); });
  hammer("chain4_bin_be.op4", [](const auto& p) { read_op4(p, "MAA"); });
  hammer("chain4_bin64.op4", [](const auto& p) { read_op4(p, "MAA"); });
}
