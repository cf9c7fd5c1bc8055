#include "polycrack/analysis/emission.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "polycrack/core/assert.hpp"

namespace polycrack {

double emissionShearWaveSpeed(const SimulationParameters& p) {
  if (p.emission.shearWaveSpeed > 0.0) return p.emission.shearWaveSpeed;
  // v_s = sqrt(G / rho), G = E_b / (2 (1 + nu)) with concrete's nu = 0.2
  constexpr double kPoissonRatio = 0.2;
  return std::sqrt(p.bonds.stiffness / (2.0 * (1.0 + kPoissonRatio) * p.material.density));
}

EmissionWindow emissionWindow(const SimulationParameters& p) {
  EmissionWindow w;
  w.distance = p.emission.clusterDistance * p.specimen.particleSize;
  w.time = w.distance / (p.emission.crackSpeedFraction * emissionShearWaveSpeed(p));
  return w;
}

MomentTensor2 breakMomentTensor(Vec2 f, Vec2 d) {
  return {f.x * d.x, f.y * d.y, 0.5 * (f.x * d.y + f.y * d.x)};
}

double scalarMoment(const MomentTensor2& m) {
  return std::sqrt(0.5 * (m.xx * m.xx + m.yy * m.yy + 2.0 * m.xy * m.xy));
}

double momentMagnitude(double m0) {
  if (!(m0 > 0.0)) return NAN;
  return 2.0 / 3.0 * std::log10(m0) - 6.0;
}

void principalMoments(const MomentTensor2& m, double* largest, double* smallest) {
  const double mean = 0.5 * (m.xx + m.yy);
  const double radius = std::hypot(0.5 * (m.xx - m.yy), m.xy);
  *largest = mean + radius;
  *smallest = mean - radius;
}

double shearRatio(const MomentTensor2& m) {
  double m1 = 0.0, m2 = 0.0;
  principalMoments(m, &m1, &m2);
  const double isotropic = 0.5 * (m1 + m2), deviatoric = 0.5 * (m1 - m2);
  const double size = std::abs(isotropic) + deviatoric;
  if (!(size > 0.0)) return 1.0;
  return 1.0 - 2.0 * isotropic / size;
}

SourceType sourceType(const MomentTensor2& m) {
  const double x = shearRatio(m);
  if (x < kTensileShearRatio) return SourceType::Tensile;
  if (x > kShearShearRatio) return SourceType::Shear;
  return SourceType::Mixed;
}

const char* sourceTypeName(SourceType type) {
  switch (type) {
    case SourceType::Tensile: return "tensile";
    case SourceType::Mixed: return "mixed";
    case SourceType::Shear: return "shear";
  }
  return "unknown";
}

Vec2 EmissionEvent::location() const {
  if (energy > 0.0) return (1.0 / energy) * energyMoment;
  return (1.0 / static_cast<double>(std::max<std::uint32_t>(breaks, 1))) * positionSum;
}

void EventCatalogue::clear() {
  events_.clear();
  eventOfBreak_.clear();
  recent_.clear();
  recentFirst_ = 0;
}

void EventCatalogue::update(std::span<const BondBreak> breaks) {
  POLYCRACK_ASSERT(window_.distance > 0.0 && window_.time > 0.0, "an event catalogue needs its window");
  const double r2 = window_.distance * window_.distance;
  for (std::size_t b = eventOfBreak_.size(); b < breaks.size(); ++b) {
    const BondBreak& k = breaks[b];
    // Drop the breaks more than T_c before this one (times never decrease).
    while (recentFirst_ < recent_.size() && k.time - breaks[recent_[recentFirst_]].time > window_.time) ++recentFirst_;
    if (recentFirst_ > 1024 && 2 * recentFirst_ > recent_.size()) {
      recent_.erase(recent_.begin(), recent_.begin() + static_cast<std::ptrdiff_t>(recentFirst_));
      recentFirst_ = 0;
    }
    // The nearest earlier break within r_c (the earliest of equally near ones).
    std::uint32_t event = static_cast<std::uint32_t>(events_.size());
    double nearest = r2;
    for (std::size_t q = recentFirst_; q < recent_.size(); ++q) {
      const Vec2 gap = breaks[recent_[q]].midpoint - k.midpoint;
      const double distance2 = dot(gap, gap);
      if (distance2 <= nearest && (event == events_.size() || distance2 < nearest)) {
        nearest = distance2;
        event = eventOfBreak_[recent_[q]];
      }
    }
    if (event == events_.size()) {
      EmissionEvent e;
      e.time = k.time;
      e.load = k.load;
      events_.push_back(e);
    }
    EmissionEvent& e = events_[event];
    e.lastTime = k.time;
    e.breaks += 1;
    e.energy += k.energy;
    e.energyMoment += k.energy * k.midpoint;
    e.positionSum += k.midpoint;
    const MomentTensor2 m = breakMomentTensor(k.force, k.chord);
    e.moment.xx += m.xx;
    e.moment.yy += m.yy;
    e.moment.xy += m.xy;
    eventOfBreak_.push_back(event);
    recent_.push_back(static_cast<std::uint32_t>(b));
  }
}

void eventDensity(std::span<const EmissionEvent> events, std::span<const Vec2> points, double radius,
                  std::span<double> density) {
  POLYCRACK_ASSERT(radius > 0.0 && density.size() == points.size(),
                   "an AE density needs a radius and a slot per point");
  const double r2 = radius * radius;
  const double area = std::numbers::pi * r2;
  for (std::size_t p = 0; p < points.size(); ++p) {
    std::size_t count = 0;
    for (const EmissionEvent& e : events) {
      const Vec2 gap = e.location() - points[p];
      if (dot(gap, gap) <= r2) ++count;
    }
    density[p] = static_cast<double>(count) / area;
  }
}

double EventCatalogue::bValue(double time, std::size_t count) const {
  magnitudes_.clear();
  for (std::size_t e = events_.size(); e-- > 0 && magnitudes_.size() < count;) {
    if (closed(events_[e], time)) magnitudes_.push_back(events_[e].magnitude());
  }
  if (magnitudes_.size() < count) return NAN;
  return akiBValue(magnitudes_).b;
}

namespace {
// The bin of a magnitude: round(M / dM), its centre bin dM.
long magnitudeBin(double m) { return std::lround(m / kMagnitudeBin); }
}  // namespace

double completenessMagnitude(std::span<const double> magnitudes) {
  long lo = 0, hi = -1;
  for (double m : magnitudes) {
    if (!std::isfinite(m)) continue;
    const long bin = magnitudeBin(m);
    if (hi < lo) {
      lo = hi = bin;
    } else {
      lo = std::min(lo, bin);
      hi = std::max(hi, bin);
    }
  }
  if (hi < lo) return NAN;
  std::vector<std::size_t> counts(static_cast<std::size_t>(hi - lo + 1), 0);
  for (double m : magnitudes) {
    if (std::isfinite(m)) ++counts[static_cast<std::size_t>(magnitudeBin(m) - lo)];
  }
  const std::size_t most = static_cast<std::size_t>(std::max_element(counts.begin(), counts.end()) - counts.begin());
  return static_cast<double>(lo + static_cast<long>(most)) * kMagnitudeBin;
}

BValueEstimate akiBValue(std::span<const double> magnitudes) {
  BValueEstimate estimate;
  estimate.b = NAN;
  estimate.completeness = completenessMagnitude(magnitudes);
  if (!std::isfinite(estimate.completeness)) return estimate;
  const long completeBin = magnitudeBin(estimate.completeness);
  double sum = 0.0;
  for (double m : magnitudes) {
    if (!std::isfinite(m)) continue;
    const long bin = magnitudeBin(m);
    if (bin < completeBin) continue;
    sum += static_cast<double>(bin) * kMagnitudeBin;
    ++estimate.count;
  }
  if (estimate.count < 2) return estimate;
  const double mean = sum / static_cast<double>(estimate.count);
  estimate.b = std::numbers::log10e / (mean - (estimate.completeness - 0.5 * kMagnitudeBin));
  return estimate;
}

}  // namespace polycrack
