// The CSV tables: the DOF-map CSV (libs/model/src/dof_csv.cpp) and the
// two-column tables of the elements (speed tables, tabulated loads, blade
// load-deflection curves: libs/elements/src/table_file.cpp). Each input is fed
// to both readers.
#include "harness.hpp"
#include "rub/model/error.hpp"
#include "rub/model/readers.hpp"
#include "table_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = rub::fuzz::write_input("input.csv", data, size);
  try {
    const rub::DofMap dofs = rub::read_dof_csv(path);
    if (dofs.size() < 1) __builtin_trap();
  } catch (const rub::InputError&) {
  }
  try {
    const auto table = rub::detail::read_two_column_table(path, 2);
    if (table.x.size() != table.y.size() || table.x.size() < 2) __builtin_trap();
  } catch (const rub::InputError&) {
  }
  return 0;
}
