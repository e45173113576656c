// Generates the small dynamic-blade model of the tip_contact example
// (data/examples/bladed_stage.toml): a rotor centreline node and six reduced
// blades, each a spring-mass cantilever with two tip nodes (leading and
// trailing edge), written as Matrix Market files with a DOF map:
//   M.mtx, K.mtx  (symmetric, lower triangle, 1-based), dofs.csv
// Usage (from the repository root):
//   build/validation/tip_contact/generate_bladed_stage data/examples/bladed_stage
// (the target generate_bladed_stage; a unit test checks the committed files are
// what this program writes).
//
// Rotor "disk" (partition rotor): x, y, z, rx, ry on bearing springs; 20 kg,
// diametral inertia 0.3 kg m^2: lateral 79.6 Hz, axial 159 Hz, tilt 91.9 Hz.
// Blade k (partition blade<k>, no stiffness link to the rotor: the tip-contact
// element couples them): tip nodes b<k>le, b<k>te with x radial, y tangential,
// z axial in the blade's own frame (blade_frame = "local" in the case), 0.05 kg
// each, clamped to the root by radial (stiff), edgewise and flap springs with a
// stagger coupling between edgewise and flap, and joined to each other
// (chordwise twist). Blade frequencies (printed by the program): 74.7, 103.1
// (twice), 125.3 Hz (flap and edgewise, in phase and twisting, mixed by the
// stagger coupling), radial 1.59 kHz.

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

namespace {

using Eigen::MatrixXd;

constexpr int kBlades = 6;
constexpr double kDiskMass = 20.0, kDiskInertia = 0.3;  // kg, kg m^2
constexpr double kLateral = 5.0e6, kAxial = 2.0e7, kTilt = 1.0e5;  // N/m, N/m, N m/rad
constexpr double kTipMass = 0.05;                                  // kg per tip node
constexpr double kRadial = 5.0e6, kEdge = 2.0e4, kFlap = 1.2e4;    // N/m, each node to the root
constexpr double kStagger = 3.0e3;  // N/m, edgewise-flap coupling at each node
constexpr double kChord = 5.0e3;    // N/m, between the two tip nodes, each direction

struct Dof {
  std::string node, component, partition;
};

void write_mtx(const std::string& path, const MatrixXd& a) {
  std::ofstream out(path);
  long nnz = 0;
  for (Eigen::Index j = 0; j < a.cols(); ++j)
    for (Eigen::Index i = j; i < a.rows(); ++i) nnz += a(i, j) != 0.0;
  out << "%%MatrixMarket matrix coordinate real symmetric\n"
      << "% written by data/examples/bladed_stage/generate_bladed_stage.cpp\n"
      << a.rows() << " " << a.cols() << " " << nnz << "\n"
      << std::setprecision(17);
  for (Eigen::Index j = 0; j < a.cols(); ++j)
    for (Eigen::Index i = j; i < a.rows(); ++i)
      if (a(i, j) != 0.0) out << i + 1 << " " << j + 1 << " " << a(i, j) << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: generate_bladed_stage OUTDIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  std::vector<Dof> dofs;
  for (const char* c : {"x", "y", "z", "rx", "ry"}) dofs.push_back({"disk", c, "rotor"});
  for (int k = 1; k <= kBlades; ++k)
    for (const char* n : {"le", "te"})
      for (const char* c : {"x", "y", "z"}) {
        std::string node = "b";
        node += std::to_string(k);
        node += n;
        std::string part = "blade";
        part += std::to_string(k);
        dofs.push_back({node, c, part});
      }
  const Eigen::Index n = static_cast<Eigen::Index>(dofs.size());
  MatrixXd m = MatrixXd::Zero(n, n), kk = MatrixXd::Zero(n, n);
  m.diagonal().head(5) << kDiskMass, kDiskMass, kDiskMass, kDiskInertia, kDiskInertia;
  kk.diagonal().head(5) << kLateral, kLateral, kAxial, kTilt, kTilt;
  Eigen::Matrix3d root;
  root << kRadial, 0.0, 0.0, 0.0, kEdge, kStagger, 0.0, kStagger, kFlap;
  for (int k = 0; k < kBlades; ++k) {
    const Eigen::Index le = 5 + 6 * k, te = le + 3;
    for (Eigen::Index a : {le, te}) {
      m.block<3, 3>(a, a) += kTipMass * Eigen::Matrix3d::Identity();
      kk.block<3, 3>(a, a) += root;
    }
    const Eigen::Matrix3d chord = kChord * Eigen::Matrix3d::Identity();
    kk.block<3, 3>(le, le) += chord;
    kk.block<3, 3>(te, te) += chord;
    kk.block<3, 3>(le, te) -= chord;
    kk.block<3, 3>(te, le) -= chord;
  }
  write_mtx(dir + "/M.mtx", m);
  write_mtx(dir + "/K.mtx", kk);
  std::ofstream csv(dir + "/dofs.csv");
  csv << "index,node,component,partition\n";
  for (Eigen::Index i = 0; i < n; ++i)
    csv << i + 1 << "," << dofs[size_t(i)].node << "," << dofs[size_t(i)].component << ","
        << dofs[size_t(i)].partition << "\n";
  // One blade's frequencies (every blade is the same).
  Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> es(kk.block(5, 5, 6, 6), m.block(5, 5, 6, 6));
  std::printf("%ld DOFs; blade frequencies (Hz):", static_cast<long>(n));
  for (Eigen::Index i = 0; i < 6; ++i)
    std::printf(" %.1f", std::sqrt(es.eigenvalues()[i]) / (2 * std::numbers::pi));
  std::printf("\n");
  return 0;
}
