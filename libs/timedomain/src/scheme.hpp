#pragma once
// Scheme coefficients of the generalised-alpha family (Chung & Hulbert 1993)
// and the Zienkiewicz-Xie type local error constant that goes with them.
//
// The step from (q_n, v_n, a_n) to t_{n+1} = t_n + h uses the Newmark updates
//   q_{n+1} = q_n + h v_n + h^2 ((1/2 - beta) a_n + beta a_{n+1})
//   v_{n+1} = v_n + h ((1 - gamma) a_n + gamma a_{n+1})
// and balances M a_{n+1-am} + C v_{n+1-af} + K q_{n+1-af} = f_{n+1-af}, with
// x_{n+1-a} = (1 - a) x_{n+1} + a x_n. Parameter choices:
//   generalised-alpha: am = (2 rho - 1)/(rho + 1), af = rho/(rho + 1)
//   HHT-alpha:         am = 0, af = (1 - rho)/(1 + rho) in [0, 1/3]
//   Newmark average acceleration: am = af = 0
// and always gamma = 1/2 - am + af, beta = (1 - am + af)^2 / 4 (second order,
// unconditionally stable, spectral radius rho at infinite frequency).

#include "rub/timedomain/marcher.hpp"

namespace rub::detail {

struct SchemeCoefficients {
  double am = 0.0;
  double af = 0.0;
  double gamma = 0.5;
  double beta = 0.25;
  // Local displacement error of one step, e = error * h^2 (a_{n+1} - a_n).
  // The algorithmic accelerations lag the true ones by delta h, delta = am - af,
  // so e = h^3 q''' (beta + delta/2 - 1/6): error = beta - gamma/2 + 1/12
  // (= beta - 1/6 for Newmark, 1/12 for average acceleration).
  double error = 1.0 / 12.0;

  static SchemeCoefficients from(Scheme scheme, double rho_inf);
};

const char* scheme_name(Scheme scheme);

}  // namespace rub::detail
