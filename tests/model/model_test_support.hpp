#pragma once
// Helpers of the libs/model tests: scratch files, captured InputError messages,
// and the chain models whose modes have closed forms.

#include <unistd.h>

#include <Eigen/SparseCore>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "rub/model/error.hpp"
#include "input_error_of.hpp"
#include "rub/model/linear_model.hpp"
#include "scratch.hpp"

namespace rub::test {

inline std::filesystem::path data_dir() { return RUB_MODEL_TEST_DATA; }

// A scratch directory for one test executable, removed when it exits.
inline std::filesystem::path scratch_dir() {
  struct Scratch {
    std::filesystem::path dir;
    Scratch() : dir(scratch_dir("rub_model_tests_", "files")) {}
    ~Scratch() {
      std::error_code ignored;
      std::filesystem::remove_all(dir.parent_path(), ignored);
    }
  };
  static const Scratch scratch;
  return scratch.dir;
}

inline std::filesystem::path write_file(const std::string& name, const std::string& text) {
  const auto path = scratch_dir() / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

using rub::testing::input_error_of;  // what() of the InputError that f throws

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// n equal masses m on springs k; the first mass is tied to ground, and the last
// one too when fixed_fixed.
inline void spring_chain(int n, double m, double k, bool fixed_fixed, bool grounded,
                         SparseMatrix* mass, SparseMatrix* stiffness) {
  std::vector<Eigen::Triplet<double>> mt, kt;
  for (int i = 0; i < n; ++i) mt.emplace_back(i, i, m);
  auto spring = [&](int a, int b) {  // b < 0: ground
    kt.emplace_back(a, a, k);
    if (b >= 0) {
      kt.emplace_back(b, b, k);
      kt.emplace_back(a, b, -k);
      kt.emplace_back(b, a, -k);
    }
  };
  if (grounded) spring(0, -1);
  for (int i = 0; i + 1 < n; ++i) spring(i, i + 1);
  if (fixed_fixed) spring(n - 1, -1);
  mass->resize(n, n);
  stiffness->resize(n, n);
  mass->setFromTriplets(mt.begin(), mt.end());
  stiffness->setFromTriplets(kt.begin(), kt.end());
}

}  // namespace rub::test
