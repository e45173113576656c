// Marcher checkpoints: save() flattens the state a restart needs into doubles, restore()
// checks and reads them back (the bit-for-bit restart of issue 15).

#include "marcher_impl.hpp"

namespace rub {

namespace {
constexpr double kCheckpointVersion = 4.0;
void put(std::vector<double>& out, const Eigen::VectorXd& x) {
  out.insert(out.end(), x.data(), x.data() + x.size());
}
}  // namespace

std::vector<double> Marcher::save() const {
  const Impl& m = *impl_;
  std::vector<double> out;
  out.push_back(kCheckpointVersion);
  out.push_back(static_cast<double>(m.model.size()));
  out.push_back(static_cast<double>(m.linear->nb()));
  out.push_back(static_cast<double>(m.slots.size()));
  out.insert(out.end(), {m.t, m.instant.t, m.instant.theta, m.instant.omega, m.instant.omega_dot});
  Eigen::VectorXd l_c;
  m.linear_force(l_c);  // stale after a step by the propagator: computed here
  const Eigen::VectorXd* lc = &l_c;
  for (const Eigen::VectorXd* x : {&m.q, &m.v, &m.a, lc, &m.f_c, &m.g_c}) put(out, *x);
  out.insert(out.end(), {m.peak_q, m.linear->omega_ref(), static_cast<double>(m.steps),
                         static_cast<double>(m.rejected), static_cast<double>(m.newton),
                         static_cast<double>(m.factorizations), m.wall, m.error_floor,
                         m.error_floor_until});
  m.controller.save(&out);
  out.push_back(static_cast<double>(m.contacts->size()));
  m.contacts->save(&out);
  std::vector<double> h;
  for (const ElementSlot& e : m.slots) {
    out.push_back(e.active_committed ? 1.0 : 0.0);
    out.push_back(e.peak_force);
    put(out, e.f_committed);
    h.clear();
    if (e.committed) e.committed->save(&h);
    out.push_back(e.committed ? static_cast<double>(h.size()) : -1.0);
    out.insert(out.end(), h.begin(), h.end());
  }
  return out;
}

void Marcher::restore(std::span<const double> s) {
  Impl& m = *impl_;
  size_t k = 0;
  auto take = [&]() {
    if (k >= s.size()) throw InputError("checkpoint: truncated");
    return s[k++];
  };
  auto take_vec = [&](Eigen::VectorXd& x) {
    for (Index i = 0; i < x.size(); ++i) x[i] = take();
  };
  if (take() != kCheckpointVersion) throw InputError("checkpoint: not a marcher checkpoint of this version");
  const double n_dofs = take(), n_b = take(), n_slots = take();
  if (n_dofs != static_cast<double>(m.model.size()) ||
      n_b != static_cast<double>(m.linear->nb()) ||
      n_slots != static_cast<double>(m.slots.size()))
    throw InputError("checkpoint: written for another model or element set");
  m.t = take();
  m.instant.t = take();
  m.instant.theta = take();
  m.instant.omega = take();
  m.instant.omega_dot = take();
  for (Eigen::VectorXd* x : {&m.q, &m.v, &m.a, &m.l_c, &m.f_c, &m.g_c}) take_vec(*x);
  m.l_c_stale = false;
  m.propagated = 0;
  m.peak_q = take();
  const double omega_ref = take();
  m.steps = static_cast<long>(take());
  m.rejected = static_cast<long>(take());
  m.newton = static_cast<long>(take());
  m.factorizations = static_cast<long>(take());
  m.wall = take();
  m.error_floor = take();
  m.error_floor_until = take();
  if (!(m.error_floor >= 0.0 && std::isfinite(m.error_floor)) || !std::isfinite(m.error_floor_until))
    throw InputError("checkpoint: the error weights' floor is out of range");
  const size_t nc = detail::StepController::kSavedSize;
  if (k + nc > s.size()) throw InputError("checkpoint: truncated");
  m.controller.load(s.data() + k);
  k += nc;
  if (take() != static_cast<double>(m.contacts->size()))
    throw InputError("checkpoint: written for another set of contact points");
  const size_t np = 2 * static_cast<size_t>(m.contacts->size());
  if (k + np > s.size()) throw InputError("checkpoint: truncated");
  m.contacts->load(s.data() + k);
  k += np;
  m.reset_histories();
  for (ElementSlot& e : m.slots) {
    e.active_committed = take() != 0.0;
    e.active = e.active_committed;
    e.peak_force = take();
    take_vec(e.f_committed);
    e.f = e.f_committed;
    const double len = take();
    if (!(len >= -1.0 && len <= static_cast<double>(s.size())))
      throw InputError("checkpoint: damaged history length of " + e.element->describe());
    if ((len >= 0.0) != (e.committed != nullptr))
      throw InputError("checkpoint: element histories differ from " + e.element->describe());
    if (len > 0.0) {
      const size_t n = static_cast<size_t>(len);
      if (k + n > s.size()) throw InputError("checkpoint: truncated");
      e.committed->load(s.subspan(k, n));
      k += n;
    }
  }
  if (k != s.size()) throw InputError("checkpoint: trailing data");
  m.init_status = Status::ok;
  if (m.linear->speed_dependent() && m.linear->omega_ref() != omega_ref) m.refresh(omega_ref);
}

}  // namespace rub
