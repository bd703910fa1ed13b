// SPDX-License-Identifier: GPL-3.0-or-later
// Material models: mobility, the Bernoulli function, intrinsic density.
#include <cmath>

#include "physics/physics.hpp"

namespace tessera {

double mobility(MobilityModel model, const CarrierParams& c, double N) {
  switch (model) {
    case MobilityModel::constant:
      return c.mu_constant;
    case MobilityModel::caughey_thomas: {
      const auto& p = c.caughey_thomas;
      return p.mu_min + (p.mu_max - p.mu_min) / (1.0 + std::pow(N / p.Nref, p.alpha));
    }
    case MobilityModel::masetti: {
      const auto& p = c.masetti;
      // Masetti's first term is written for N > 0; at N = 0 it vanishes
      // whenever Pc > 0 and equals mu_min1 when Pc = 0 (limit of exp(-Pc/N)).
      const double first = p.Pc > 0 ? (N > 0 ? p.mu_min1 * std::exp(-p.Pc / N) : 0.0) : p.mu_min1;
      const double last = N > 0 ? p.mu1 / (1.0 + std::pow(p.Cs / N, p.beta)) : 0.0;
      return first + (p.mu_max - p.mu_min2) / (1.0 + std::pow(N / p.Cr, p.alpha)) - last;
    }
  }
  return c.mu_constant;
}

double bernoulli(double x) {
  const double ax = std::abs(x);
  if (ax < 1e-5) return 1.0 - 0.5 * x + x * x / 12.0;  // series, avoids 0/0
  if (x > 700) return x * std::exp(-x);
  return x / std::expm1(x);
}

double bernoulli_derivative(double x) {
  const double ax = std::abs(x);
  if (ax < 1e-4) return -0.5 + x / 6.0 - x * x * x / 180.0;
  if (x > 700) return (1.0 - x) * std::exp(-x);
  // d/dx [x/(e^x-1)] = (e^x - 1 - x e^x)/(e^x - 1)^2 = B(x)(1 - B(x)) / x - B(x)
  const double b = bernoulli(x);
  return b * (1.0 - b) / x - b;
}

}  // namespace tessera
