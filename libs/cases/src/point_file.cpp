#include "rub/cases/point_file.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "rub/cases/output_folder.hpp"
#include "rub/model/error.hpp"
#include "rub/model/input_file.hpp"
#include "toml_params.hpp"

namespace rub {
namespace {
// The most harmonics rubhb computes (HarmonicOptions::validate).
constexpr long kMaxHarmonics = 4096;
}  // namespace

void HarmonicPoint::state_at(double t, Eigen::VectorXd* q, Eigen::VectorXd* v) const {
  const auto n = static_cast<Index>(labels.size());
  q->setZero(n);
  v->setZero(n);
  const double w = base_frequency();
  for (Index i = 0; i < n; ++i) {
    (*q)(i) = coefficients(i, 0);
    for (int k = 1; k <= harmonics; ++k) {
      const double a = coefficients(i, 2 * k - 1), b = coefficients(i, 2 * k);
      const double c = std::cos(k * w * t), s = std::sin(k * w * t);
      (*q)(i) += a * c + b * s;
      (*v)(i) += k * w * (-a * s + b * c);
    }
  }
}

HarmonicPoint read_point_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in || std::filesystem::is_directory(file))
    throw InputError(file.string() + ": cannot open the point file");
  check_input_file(file, kMaxCaseFileBytes, "point file");
  std::ostringstream text;
  text << in.rdbuf();
  detail::CaseContext ctx;
  ctx.file = file.string();
  ctx.base = std::filesystem::absolute(file).parent_path();
  toml::table root;
  try {
    root = toml::parse(std::string_view(text.str()), std::string_view(ctx.file));
  } catch (const toml::parse_error& e) {
    throw InputError(detail::location(ctx, e.source()) + ": TOML syntax error: " +
                     std::string(e.description()));
  }
  const detail::TomlParams top(&root, "", "", &ctx);
  HarmonicPoint p;
  p.omega = top.number("omega");
  if (!(p.omega >= 0.0) || !std::isfinite(p.omega)) throw top.error("omega", "must be >= 0");
  const long nu = top.integer_or("nu", 1);
  if (nu < 1 || nu > 1000) throw top.error("nu", "must be in [1, 1000]");
  p.nu = static_cast<int>(nu);
  const long h = top.integer("harmonics");
  if (h < 0 || h > kMaxHarmonics)
    throw top.error("harmonics", "must be in [0, " + std::to_string(kMaxHarmonics) + "]");
  p.harmonics = static_cast<int>(h);
  p.stable = top.boolean_or("stable", true);
  p.index = top.integer_or("index", 0);
  const detail::TomlParams coeffs = top.child("coefficients");
  const std::vector<std::string> labels = coeffs.keys();
  // Every row's length is checked before the matrix is allocated: a header that
  // lies about H cannot ask for memory the file does not hold.
  for (const std::string& label : labels) {
    const toml::node* n = coeffs.node(label);
    const toml::array* a = n ? n->as_array() : nullptr;
    if (!a)
      throw coeffs.error(label, "expected an array of 2H + 1 numbers (quote dotted labels: "
                                "\"disk.x\" = [...])");
    if (a->size() != static_cast<size_t>(2 * p.harmonics + 1))
      throw coeffs.error(label, "has " + std::to_string(a->size()) +
                                    " numbers; expected 2H + 1 = " +
                                    std::to_string(2 * p.harmonics + 1));
  }
  p.coefficients.resize(static_cast<Index>(labels.size()), 2 * p.harmonics + 1);
  for (size_t i = 0; i < labels.size(); ++i) {
    const std::vector<double> c = coeffs.numbers(labels[i]);
    for (size_t k = 0; k < c.size(); ++k) {
      if (!std::isfinite(c[k])) throw coeffs.error(labels[i], "entries must be finite");
      p.coefficients(static_cast<Index>(i), static_cast<Index>(k)) = c[k];
    }
    p.labels.push_back(labels[i]);
  }
  top.check_unknown();
  return p;
}

namespace {
std::string num(double x) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof(buf), x);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}
}  // namespace

void write_point_file(const std::filesystem::path& file, const HarmonicPoint& p) {
  std::ostringstream s;
  s << "# rub harmonic-balance point (layout: rub/cases/point_file.hpp)\n";
  s << "# q(t) = c0 + sum_k (a_k cos(k w t) + b_k sin(k w t)), w = omega / nu, theta(0) = 0\n";
  if (p.index > 0) s << "index = " << p.index << "\n";
  s << "omega = " << num(p.omega) << "   # rad/s\n";
  s << "nu = " << p.nu << "\n";
  s << "harmonics = " << p.harmonics << "\n";
  s << "stable = " << (p.stable ? "true" : "false") << "\n\n[coefficients]   # c0, a1, b1, ..., aH, bH\n";
  for (size_t i = 0; i < p.labels.size(); ++i) {
    s << "\"" << p.labels[i] << "\" = [";
    for (Index k = 0; k < p.coefficients.cols(); ++k)
      s << (k ? ", " : "") << num(p.coefficients(static_cast<Index>(i), k));
    s << "]\n";
  }
  write_file_atomically(file, s.view());
}

void seed_state(const HarmonicPoint& point, const DofMap& dofs, const std::filesystem::path& file,
                Eigen::VectorXd* q, Eigen::VectorXd* v) {
  Eigen::VectorXd qp, vp;
  point.state_at(0.0, &qp, &vp);
  q->setZero(dofs.size());
  v->setZero(dofs.size());
  std::vector<bool> given(static_cast<size_t>(dofs.size()), false);
  for (size_t i = 0; i < point.labels.size(); ++i) {
    const auto row = dofs.find(point.labels[i]);
    if (!row)
      throw InputError(file.string() + ": [coefficients] '" + point.labels[i] +
                       "' is not a DOF of the case's model");
    (*q)(*row) = qp(static_cast<Index>(i));
    (*v)(*row) = vp(static_cast<Index>(i));
    given[static_cast<size_t>(*row)] = true;
  }
  for (Index i = 0; i < dofs.size(); ++i)
    if (!given[static_cast<size_t>(i)])
      throw InputError(file.string() + ": [coefficients] has no entry for DOF '" + dofs.label(i) +
                       "' of the case's model");
}

}  // namespace rub
