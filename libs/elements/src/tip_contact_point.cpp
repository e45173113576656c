// TipContact: one contact point's kinematics, its load from the normal law, the
// tip force and the chain rule to the element's DOFs (tip_contact.hpp gives the
// formulas), and the assembly over the points for evaluate() / evaluate_sparse().
#include <cmath>
#include <limits>

#include "element_support.hpp"
#include "rub/elements/tip_contact.hpp"
#include "tip_contact_work.hpp"

namespace rub {

using detail::TipAngles;
using detail::TipWork;

namespace {

inline double value(Index j, ConstVec x) { return j >= 0 ? x[j] : 0.0; }
inline Eigen::Vector3d node(const NodeRows& n, ConstVec x) {
  return {value(n.x, x), value(n.y, x), value(n.z, x)};
}

}  // namespace

Status TipContact::point(const Step& step, const TipAngles& ang, ConstVec q, ConstVec v,
                         const History* committed, History* trial, int i, bool jacobians,
                         TipWork* w) const {
  const Point& pt = points_[size_t(i)];
  const double om = step.to.omega, t = step.to.t;
  const double R = pt.radius, h = pt.axial;
  const int k = pt.blade;
  // The point's nominal angle phi_kp and the blade's current angle theta + beta_k.
  const double cp = ang.c * pt.cos_offset - ang.s * pt.sin_offset;
  const double sp = ang.s * pt.cos_offset + ang.c * pt.sin_offset;
  const double phi = ang.theta + pt.offset;
  const double cb = ang.c * beta_cos_[size_t(k)] - ang.s * beta_sin_[size_t(k)];
  const double sb = ang.s * beta_cos_[size_t(k)] + ang.c * beta_sin_[size_t(k)];
  const Eigen::Vector3d er(cp, sp, 0.0), et(-sp, cp, 0.0), ez(0.0, 0.0, 1.0);

  // Tip displacement d = T q (relative to the casing centre), T v, and (dT/dphi) q.
  Eigen::Vector3d d = Eigen::Vector3d::Zero(), dv = d, dphi_q = d;
  double ax = 0.0, ay = 0.0;
  if (has_rotor_) {
    d += Eigen::Vector3d(value(rotor_.x, q), value(rotor_.y, q), value(rotor_.z, q));
    dv += Eigen::Vector3d(value(rotor_.x, v), value(rotor_.y, v), value(rotor_.z, v));
    ax = value(rotor_.rx, q), ay = value(rotor_.ry, q);
    if (rotor_.rx >= 0 || rotor_.ry >= 0) {
      const double vax = value(rotor_.rx, v), vay = value(rotor_.ry, v);
      d += Eigen::Vector3d(h * ay, -h * ax, R * (ax * sp - ay * cp));
      dv += Eigen::Vector3d(h * vay, -h * vax, R * (vax * sp - vay * cp));
      dphi_q.z() += R * (ax * cp + ay * sp);
    }
  }
  if (tip_nodes_ > 0) {
    Eigen::Vector3d um = Eigen::Vector3d::Zero(), vm = um;
    for (int n = 0; n < tip_nodes_; ++n) {
      const double wgt = weights_[size_t(pt.track * tip_nodes_ + n)];
      if (wgt == 0.0) continue;
      const NodeRows& nr = tip_local_[size_t(k * tip_nodes_ + n)];
      um += wgt * node(nr, q);
      vm += wgt * node(nr, v);
    }
    const Eigen::Vector3d ul = blade_map_[size_t(k)] * um, vl = blade_map_[size_t(k)] * vm;
    d += Eigen::Vector3d(cb * ul.x() - sb * ul.y(), sb * ul.x() + cb * ul.y(), ul.z());
    dv += Eigen::Vector3d(cb * vl.x() - sb * vl.y(), sb * vl.x() + cb * vl.y(), vl.z());
    dphi_q += Eigen::Vector3d(-sb * ul.x() - cb * ul.y(), cb * ul.x() - sb * ul.y(), 0.0);
  }
  if (centre_local_) {
    d -= node(*centre_local_, q);
    dv -= node(*centre_local_, v);
  }

  // Contact geometry about the casing centre.
  Eigen::Vector3d nc = er, tc = et;
  double phic = phi, gap, rho;
  if (pt.projection) {
    gap = er.dot(d);  // rho - R in the limit R -> infinity
    rho = std::numeric_limits<double>::infinity();
  } else {
    // Without cancellation against R: rho - R = d . (2 R e_r + d) / (rho + R) and
    // the angle of D from e_r(phi_kp) = atan2(e_t . d, R + e_r . d).
    const double dr = er.dot(d), dt = et.dot(d), dd = d.x() * d.x() + d.y() * d.y();
    const double dx = R * cp + d.x(), dy = R * sp + d.y();
    rho = std::hypot(dx, dy);
    nc = Eigen::Vector3d(dx / rho, dy / rho, 0.0);
    tc = Eigen::Vector3d(-nc.y(), nc.x(), 0.0);
    phic = phi + std::atan2(dt, R + dr);
    gap = (2.0 * R * dr + dd) / (rho + R);
  }
  // Ring displacement and velocity at phi_c and their phi_c derivatives.
  Eigen::Vector3d uc = Eigen::Vector3d::Zero(), ucp = uc, vc = uc, vcp = uc;
  RingWeights rw;
  if (!ring_.empty()) {
    rw = ring_.weights(phic);
    const NodeRows& na = ring_local_[size_t(rw.a)];
    const NodeRows& nb = ring_local_[size_t(rw.b)];
    const Eigen::Vector3d ua = node(na, q), ub = node(nb, q), va = node(na, v), vb = node(nb, v);
    uc = rw.wa * ua + rw.wb * ub;
    ucp = rw.dw * (ub - ua);
    vc = rw.wa * va + rw.wb * vb;
    vcp = rw.dw * (vb - va);
  }
  double slope = 0.0;
  const double reduction = profile_.empty() ? 0.0 : profile_.reduction(phic, t, &slope);
  const double ta = tan_hade_, sa = sin_hade_, ca = cos_hade_;
  const double incursion = gap - clearance_ + reduction - uc.dot(nc) + ta * (uc.z() - d.z());
  // d E / d phi_c at fixed tip position and casing DOFs.
  const double e_phi = slope - (ucp.dot(nc) + uc.dot(tc)) + ta * ucp.z();

  TipKinematics& kin = w->kin;
  kin.point = i;
  kin.blade = k;
  kin.track = pt.track;
  kin.incursion = incursion;
  kin.angle = phic;
  kin.radius = pt.projection ? 0.0 : R;
  kin.tip_speed = pt.projection ? 0.0 : std::abs(om) * R;
  const Status status = law_->evaluate(step, kin, committed, trial, &w->load);
  if (status != Status::ok) return status;
  const TipLoad& L = w->load;
  w->active = L.contact || L.load != 0.0 || L.friction != 0.0 || L.wipeout_t != 0.0 ||
              L.wipeout_a != 0.0;
  w->m = 0;
  if (!w->active) {
    w->force.setZero();
    w->casing_force.setZero();
    w->friction_force = 0.0;
    return Status::ok;
  }

  // Sliding velocity of the tip relative to the casing, in (e_t, g).
  Eigen::Vector3d vrel = dv - vc;
  if (!pt.projection) vrel += om * (R * et + dphi_q);
  const Eigen::Vector3d g = sa * nc + ca * ez;
  const double vt = vrel.dot(tc), vg = vrel.dot(g);
  const FrictionDirection fd = friction_direction(friction_, om, vt, vg);
  const double ft = L.friction / ca;
  const double fr_ = -L.load - ft * fd.a * sa;
  const double ft_ = -ft * fd.t + L.wipeout_t;
  const double fz_ = L.load * ta - ft * fd.a * ca + L.wipeout_a;
  w->force = fr_ * nc + ft_ * tc + fz_ * ez;
  w->casing_force = w->force - (L.wipeout_t * tc + L.wipeout_a * ez);
  w->friction_force = ft * std::hypot(fd.t, fd.a);

  // Local columns: a_j = d(tip position)/d q_j (rotor, blade), -e_c (centre
  // node), -N e_c (ring: enters E and v explicitly); a_j is also the force map.
  int m = 0;
  auto column = [&](Index local, const Eigen::Vector3d& a, const Eigen::Vector3d& aphi,
                    const Eigen::Vector3d& bphi, bool casing, bool ring) {
    if (local < 0) return;
    w->col[m] = local;
    w->a.col(m) = a;
    w->aphi.col(m) = aphi;
    w->bphi.col(m) = bphi;
    w->casing[m] = casing;
    w->ring[m] = ring;
    ++m;
  };
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  const Eigen::Vector3d ex(1.0, 0.0, 0.0), ey(0.0, 1.0, 0.0);
  w->a.resize(3, max_columns_);
  w->aphi.resize(3, max_columns_);
  w->bphi.resize(3, max_columns_);
  if (has_rotor_) {
    column(rotor_.x, ex, zero, zero, false, false);
    column(rotor_.y, ey, zero, zero, false, false);
    column(rotor_.z, ez, zero, zero, false, false);
    column(rotor_.rx, Eigen::Vector3d(0.0, -h, R * sp), Eigen::Vector3d(0.0, 0.0, R * cp), zero,
           false, false);
    column(rotor_.ry, Eigen::Vector3d(h, 0.0, -R * cp), Eigen::Vector3d(0.0, 0.0, R * sp), zero,
           false, false);
  }
  if (tip_nodes_ > 0) {
    Eigen::Matrix3d rot, drot;
    rot << cb, -sb, 0.0, sb, cb, 0.0, 0.0, 0.0, 1.0;
    drot << -sb, -cb, 0.0, cb, -sb, 0.0, 0.0, 0.0, 0.0;
    const Eigen::Matrix3d map = rot * blade_map_[size_t(k)];
    const Eigen::Matrix3d dmap = drot * blade_map_[size_t(k)];
    for (int n = 0; n < tip_nodes_; ++n) {
      const double wgt = weights_[size_t(pt.track * tip_nodes_ + n)];
      if (wgt == 0.0) continue;
      const NodeRows& nr = tip_local_[size_t(k * tip_nodes_ + n)];
      column(nr.x, wgt * map.col(0), wgt * dmap.col(0), zero, false, false);
      column(nr.y, wgt * map.col(1), wgt * dmap.col(1), zero, false, false);
      column(nr.z, wgt * map.col(2), wgt * dmap.col(2), zero, false, false);
    }
  }
  if (centre_local_) {
    column(centre_local_->x, -ex, zero, zero, true, false);
    column(centre_local_->y, -ey, zero, zero, true, false);
    column(centre_local_->z, -ez, zero, zero, true, false);
  }
  if (!ring_.empty()) {
    const NodeRows& na = ring_local_[size_t(rw.a)];
    const NodeRows& nb = ring_local_[size_t(rw.b)];
    column(na.x, -rw.wa * ex, zero, rw.dw * ex, true, true);
    column(na.y, -rw.wa * ey, zero, rw.dw * ey, true, true);
    column(na.z, -rw.wa * ez, zero, rw.dw * ez, true, true);
    column(nb.x, -rw.wb * ex, zero, -rw.dw * ex, true, true);
    column(nb.y, -rw.wb * ey, zero, -rw.dw * ey, true, true);
    column(nb.z, -rw.wb * ez, zero, -rw.dw * ez, true, true);
  }
  w->m = m;
  if (!jacobians) return Status::ok;

  // State rows: d phi_c, d E, d v_t, d v_g with respect to q, and d v_t, d v_g / d v.
  const double dvt_dphi = -vrel.dot(nc) - vcp.dot(tc);
  const double dvg_dphi = sa * vrel.dot(tc) - vcp.dot(g);
  const Eigen::Vector3d e_dir = nc - ta * ez;
  for (detail::TipRow* r : {&w->dE, &w->dphi, &w->dvt_q, &w->dvg_q, &w->dvt_v, &w->dvg_v, &w->bE,
                    &w->bphi_c, &w->bvt, &w->bvg})
    r->resize(m);
  for (int j = 0; j < m; ++j) {
    const Eigen::Vector3d a = w->a.col(j), aphi = w->aphi.col(j);
    const double dphi = (w->ring[j] || pt.projection) ? 0.0 : tc.dot(a) / rho;
    w->dphi[j] = dphi;
    w->dE[j] = a.dot(e_dir) + e_phi * dphi;
    w->dvt_v[j] = a.dot(tc);
    w->dvg_v[j] = a.dot(g);
    w->dvt_q[j] = om * tc.dot(aphi) + dvt_dphi * dphi;
    w->dvg_q[j] = om * g.dot(aphi) + dvg_dphi * dphi;
  }
  // Derivatives of the local force components (r, t, z) along E, phi_c, v_t, v_g.
  const double pe = L.dload_dE, pphi = L.dload_dphi;
  const double fte = L.dfriction_dE / ca, ftphi = L.dfriction_dphi / ca;
  const double st = fd.t, sg = fd.a;
  const Eigen::Vector3d k_e = nc * (-pe - sa * sg * fte) + tc * (-st * fte + L.dwipeout_t_dE) +
                              ez * (ta * pe - ca * sg * fte + L.dwipeout_a_dE);
  const Eigen::Vector3d k_phi = nc * (-pphi - sa * sg * ftphi) +
                                tc * (-st * ftphi + L.dwipeout_t_dphi) +
                                ez * (ta * pphi - ca * sg * ftphi + L.dwipeout_a_dphi) +
                                (fr_ * tc - ft_ * nc);
  const Eigen::Vector3d k_vt = nc * (-sa * ft * fd.da_dvt) + tc * (-ft * fd.dt_dvt) +
                               ez * (-ca * ft * fd.da_dvt);
  const Eigen::Vector3d k_vg = nc * (-sa * ft * fd.da_dva) + tc * (-ft * fd.dt_dva) +
                               ez * (-ca * ft * fd.da_dva);
  // The casing reacts F - F_w.
  const Eigen::Vector3d kc_e = k_e - (tc * L.dwipeout_t_dE + ez * L.dwipeout_a_dE);
  const Eigen::Vector3d kc_phi =
      k_phi - (tc * L.dwipeout_t_dphi + ez * L.dwipeout_a_dphi - L.wipeout_t * nc);
  for (int j = 0; j < m; ++j) {
    const Eigen::Vector3d a = w->a.col(j);
    const bool c = w->casing[j];
    w->bE[j] = a.dot(c ? kc_e : k_e);
    w->bphi_c[j] = a.dot(c ? kc_phi : k_phi) + w->bphi.col(j).dot(c ? w->casing_force : w->force);
    w->bvt[j] = a.dot(k_vt);
    w->bvg[j] = a.dot(k_vg);
  }
  return Status::ok;
}

template <class Add>
Status TipContact::accumulate(const Step& step, ConstVec q, ConstVec v, const History* committed,
                              Vec force, bool want_q, bool want_v, History* trial,
                              Add&& add) const {
  force.setZero();
  if (trial && committed && has_history_) law_->begin_trial(*committed, trial);
  const TipAngles ang(step);
  TipWork w;
  detail::TipScreen screened;
  screen(step, q, &screened);
  want_v = want_v && friction_.sense == FrictionSense::sliding;
  for (int i = 0; i < contact_points(); ++i) {
    if (clear(screened, ang, q, i)) continue;  // proved open: no load, nothing written
    const Status s = point(step, ang, q, v, committed, trial, i, want_q || want_v, &w);
    if (s != Status::ok) return s;
    if (!w.active) continue;
    for (int j = 0; j < w.m; ++j)
      force[w.col[j]] += w.a.col(j).dot(w.casing[j] ? w.casing_force : w.force);
    if (want_q)
      for (int j = 0; j < w.m; ++j)
        for (int l = 0; l < w.m; ++l) {
          const double x = w.bE[j] * w.dE[l] + w.bphi_c[j] * w.dphi[l] + w.bvt[j] * w.dvt_q[l] +
                           w.bvg[j] * w.dvg_q[l];
          if (x != 0.0) add(0, w.col[j], w.col[l], x);
        }
    if (want_v)
      for (int j = 0; j < w.m; ++j)
        for (int l = 0; l < w.m; ++l) {
          const double x = w.bvt[j] * w.dvt_v[l] + w.bvg[j] * w.dvg_v[l];
          if (x != 0.0) add(1, w.col[j], w.col[l], x);
        }
  }
  return detail::finite_or_retry(force);
}

Status TipContact::evaluate(const Step& step, ConstVec q, ConstVec v, const History* committed,
                            Vec force, Mat* dfdq, Mat* dfdv, History* trial) const {
  detail::zero_jacobians(dfdq, dfdv);
  Mat* out[2] = {dfdq, dfdv};
  return accumulate(step, q, v, committed, force, dfdq != nullptr, dfdv != nullptr, trial,
                    [&out](int which, Index r, Index c, double x) { (*out[which])(r, c) += x; });
}

Status TipContact::evaluate_sparse(const Step& step, ConstVec q, ConstVec v,
                                   const History* committed, Vec force,
                                   std::vector<Triplet>* dfdq, std::vector<Triplet>* dfdv,
                                   History* trial) const {
  if (dfdq) dfdq->clear();
  if (dfdv) dfdv->clear();
  std::vector<Triplet>* out[2] = {dfdq, dfdv};
  return accumulate(step, q, v, committed, force, dfdq != nullptr, dfdv != nullptr, trial,
                    [&out](int which, Index r, Index c, double x) {
                      out[which]->emplace_back(r, c, x);
                    });
}

}  // namespace rub
