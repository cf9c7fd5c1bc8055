#pragma once
// The random strength of the bonds (docs/model.md, "Mesostructure"): a multiplier w per bond of
// its break strain and break rotation, mean 1 and coefficient of variation c
// (mesostructure.strength_spread), from a seeded stream in bond order.
#include "polycrack/core/rng.hpp"
#include "polycrack/model/parameters.hpp"

namespace polycrack {

// The Weibull modulus m [-] of the Weibull law of mean 1 and coefficient of variation c in
// (0, 1]: the root of Gamma(1 + 2/m) / Gamma(1 + 1/m)^2 = 1 + c^2 (the CoV falls monotonically
// with m), by bisection on log m to 1e-14 relative. c = 0.2: m = 5.797.
double weibullModulusForSpread(double spread);

// The mean and standard deviation of w = 1 + c Z, Z standard normal, truncated to w > 0
// (Johnson, Kotz and Balakrishnan 1994, section 10.1): with a = -1/c, r = phi(a) / (1 - Phi(a)),
//   mean = 1 + c r,  variance = c^2 (1 + a r - r^2).
// (For c <= 0.25 the truncation changes the mean by < 1e-14.)
void truncatedGaussianMoments(double spread, double* mean, double* standardDeviation);

// Draws the multipliers. Weibull: w = lambda (-ln(1 - u))^(1/m), lambda = 1 / Gamma(1 + 1/m)
// (mean 1). Gaussian: w = 1 + c sqrt(-2 ln(1 - u1)) cos(2 pi u2) (Box and Muller 1958), drawn
// again while w <= 0. Both redraw w = 0 (u = 0, probability 2^-53), so w > 0 always.
// Spread 0: w = 1 without a draw.
class StrengthScatter {
 public:
  StrengthScatter(const MesostructureParameters& parameters);
  // spread c [-] in [0, 1], the law, the stream's seed.
  StrengthScatter(double spread, StrengthDistribution distribution, std::uint64_t seed);
  double draw();

 private:
  Rng rng_;
  StrengthDistribution distribution_;
  double spread_ = 0.0;
  double weibullModulus_ = 0.0;
  double weibullScale_ = 1.0;
};

}  // namespace polycrack
