// Point files of rubhb (libs/cases/src/point_file.cpp), then seed_state() on a
// two-DOF model as rubtm --seed does.
#include "harness.hpp"
#include "rub/cases/point_file.hpp"
#include "rub/model/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const rub::DofMap dofs({rub::DofInfo{"disk", "x", rub::Partition::rotor, -1},
                                 rub::DofInfo{"disk", "y", rub::Partition::rotor, -1}});
  const auto path = rub::fuzz::write_input("0001.toml", data, size);
  try {
    const rub::HarmonicPoint p = rub::read_point_file(path);
    Eigen::VectorXd q, v;
    rub::seed_state(p, dofs, path, &q, &v);
    if (!q.allFinite() || !v.allFinite()) __builtin_trap();
  } catch (const rub::InputError&) {
  }
  return 0;
}
