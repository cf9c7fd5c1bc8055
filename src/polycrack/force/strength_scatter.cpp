#include "polycrack/force/strength_scatter.hpp"

#include <cmath>
#include <numbers>

namespace polycrack {
namespace {

double weibullSpread(double modulus) {
  const double g1 = std::tgamma(1.0 + 1.0 / modulus), g2 = std::tgamma(1.0 + 2.0 / modulus);
  return std::sqrt(g2 / (g1 * g1) - 1.0);
}

}  // namespace

double weibullModulusForSpread(double spread) {
  double lo = std::log(0.5), hi = std::log(1.0e4);  // m in [0.5, 1e4]: CoV from 2.24 to 1.3e-4
  while (hi - lo > 1e-14 * std::max(1.0, std::abs(lo))) {
    const double mid = 0.5 * (lo + hi);
    if (weibullSpread(std::exp(mid)) > spread) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return std::exp(0.5 * (lo + hi));
}

void truncatedGaussianMoments(double c, double* mean, double* standardDeviation) {
  const double a = -1.0 / c;
  const double density = std::exp(-0.5 * a * a) / std::sqrt(2.0 * std::numbers::pi);
  const double above = 0.5 * std::erfc(a / std::numbers::sqrt2);  // 1 - Phi(a)
  const double r = density / above;
  *mean = 1.0 + c * r;
  *standardDeviation = c * std::sqrt(1.0 + a * r - r * r);
}

StrengthScatter::StrengthScatter(const MesostructureParameters& p)
    : StrengthScatter(p.strengthSpread, p.strengthDistribution, p.strengthSeed) {}

StrengthScatter::StrengthScatter(double spread, StrengthDistribution distribution, std::uint64_t seed)
    : rng_(seed), distribution_(distribution), spread_(spread) {
  if (spread_ > 0.0 && distribution_ == StrengthDistribution::Weibull) {
    weibullModulus_ = weibullModulusForSpread(spread_);
    weibullScale_ = 1.0 / std::tgamma(1.0 + 1.0 / weibullModulus_);
  }
}

double StrengthScatter::draw() {
  if (!(spread_ > 0.0)) return 1.0;
  double w = 0.0;
  while (!(w > 0.0)) {
    if (distribution_ == StrengthDistribution::Weibull) {
      w = weibullScale_ * std::pow(-std::log(1.0 - rng_.uniform01()), 1.0 / weibullModulus_);
    } else {
      const double radius = std::sqrt(-2.0 * std::log(1.0 - rng_.uniform01()));
      w = 1.0 + spread_ * radius * std::cos(2.0 * std::numbers::pi * rng_.uniform01());
    }
  }
  return w;
}

}  // namespace polycrack
