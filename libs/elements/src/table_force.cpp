// The table force (table_force.hpp) and its declaration.

#include "rub/elements/table_force.hpp"

#include <algorithm>
#include <cmath>

#include "element_support.hpp"
#include "rub/elements/discontinuities.hpp"
#include "rub/elements/element_declaration.hpp"
#include "rub/elements/periodicity.hpp"
#include "table_file.hpp"

namespace rub {
namespace {

class TableForce final : public Element, public HarmonicFreeze, public Discontinuities {
 public:
  explicit TableForce(const TableForceParams& p)
      : dof_(p.dof), t_(p.t), f_(p.force), description_(detail::describe_element(p.where, "table_force")) {
    if (p.dof < 0) detail::bad_param(p.where, "table_force", "dof", double(p.dof), "must be a model row");
    detail::require_finite(p.where, "table_force", "scale", p.scale);
    if (t_.empty() || t_.size() != f_.size())
      throw InputError((p.where.empty() ? std::string("table_force") : p.where) +
                       " file: the table needs (t, force) rows");
    for (size_t i = 0; i < t_.size(); ++i) {
      if (i > 0 && !(t_[i] > t_[i - 1]))
        throw InputError((p.where.empty() ? std::string("table_force") : p.where) +
                         " file: times must increase strictly (row " + std::to_string(i + 1) + ")");
      f_[i] *= p.scale;
    }
  }
  std::span<const Index> dofs() const override { return {&dof_, 1}; }
  Traits traits() const override {
    Traits t;
    t.state_independent = true;
    t.periodic = false;  // a force in time, not in the rotor angle
    return t;
  }
  std::string aperiodic_reason(int) const override {
    return description_ + " file: a force tabulated in time is not periodic in the rotor angle";
  }
  std::unique_ptr<Element> frozen(std::optional<double>) const override { return nullptr; }
  std::string describe() const override { return description_; }
  // The table's corners: the force's slope jumps there.
  void discontinuities(std::vector<double>* times, std::vector<AngleMark>*) const override {
    times->insert(times->end(), t_.begin(), t_.end());
  }
  Status evaluate(const Step& step, ConstVec, ConstVec, const History*, Vec force, Mat* dfdq,
                  Mat* dfdv, History*) const override {
    const double t = step.to.t;
    if (t <= t_.front()) {
      force[0] = f_.front();
    } else if (t >= t_.back()) {
      force[0] = f_.back();
    } else {
      const size_t hi = static_cast<size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin());
      const size_t lo = hi - 1;
      const double s = (t - t_[lo]) / (t_[hi] - t_[lo]);
      force[0] = (1.0 - s) * f_[lo] + s * f_[hi];
    }
    detail::zero_jacobians(dfdq, dfdv);
    return detail::finite_or_retry(force);
  }

 private:
  Index dof_;
  std::vector<double> t_, f_;
  std::string description_;
};

std::unique_ptr<Element> build(const DeclaredParams& p) {
  const Index dof = p.dof("dof");
  TableForceParams s = read_force_table(p.path("file"));
  s.dof = dof;
  s.scale = p.number("scale");
  s.where = p.where();
  return make_table_force(s);
}

}  // namespace

std::unique_ptr<Element> make_table_force(const TableForceParams& p) {
  return std::make_unique<TableForce>(p);
}

TableForceParams read_force_table(const std::filesystem::path& file) {
  auto table = detail::read_two_column_table(file, 1);
  TableForceParams p;
  p.t = std::move(table.x);
  p.force = std::move(table.y);
  return p;
}

const ElementDeclaration& table_force_declaration() {
  static const ElementDeclaration d{
      .table = {.name = "table_force",
                .summary = "load force(t) on one DOF from a (t, force) table",
                .header = "table_force.hpp",
                .keys = {{.name = "dof", .kind = KeyKind::dof, .meaning = "the loaded DOF"},
                         {.name = "file",
                          .kind = KeyKind::path,
                          .constraint = "CSV rows t, force; t increasing",
                          .meaning = "the table: linear interpolation, held at the end values"},
                         {.name = "scale",
                          .kind = KeyKind::number,
                          .fallback = decl::value(1.0),
                          .range = decl::finite(),
                          .meaning = "factor on the tabulated force"}},
                .examples = {"dof = \"disk.x\"\nfile = \"force.csv\"\nscale = 2.0"}},
      .build = build};
  return d;
}

}  // namespace rub
