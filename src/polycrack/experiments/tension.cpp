#include "polycrack/experiments/tension.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "polycrack/experiments/channels.hpp"
#include "polycrack/formats/number_format.hpp"
#include "polycrack/sim/body_control.hpp"
#include "polycrack/specimen/generator.hpp"
#include "polycrack/specimen/outline.hpp"

namespace polycrack {

std::vector<Channel> tensionChannels() {
  return {
      {channel::kTime, "time [s]"},
      {channel::kDisplacement, "upper grip travel, upwards positive [m]"},
      {channel::kLoad, "(load_upper_N + load_lower_N) / 2, tension positive [N]"},
      {channel::kStress, "tensile stress P / (w d), w the smallest cross-section between the grips [Pa]"},
      {channel::kStrainNominal, "grip travel / free length between the grips, tension positive [-]"},
      {channel::kBrokenBars, "bonds broken since the start [count]"},
      {channel::kKineticEnergy, "kinetic energy of the particles [J]"},
      {channel::kContacts, "active particle-particle and particle-body contacts [count]"},
      {channel::kStep, "time steps since the start [count]"},
      {channel::kLoadUpper, "interval mean of the upper grip's pull, tension positive [N]"},
      {channel::kLoadLower, "interval mean of the lower grip's pull, tension positive [N]"},
  };
}

double gripLength(const SimulationParameters& p) {
  return p.loading.gripLength > 0.0 ? p.loading.gripLength : 2.0 * p.specimen.particleSize;
}

double smallestCrossSection(const std::vector<Vec2>& outline, double y0, double y1) {
  constexpr int kLevels = 1000;
  double smallest = std::numeric_limits<double>::infinity();
  std::vector<double> crossings;
  for (int k = 0; k < kLevels; ++k) {
    const double y = y0 + (y1 - y0) * (k + 0.5) / kLevels;
    crossings.clear();
    for (std::size_t e = 0; e < outline.size(); ++e) {
      const Vec2 p = outline[e], q = outline[(e + 1) % outline.size()];
      // The half-open rule of outlineContains: an edge counts when exactly one end lies above y.
      if ((p.y > y) != (q.y > y)) crossings.push_back(p.x + (y - p.y) / (q.y - p.y) * (q.x - p.x));
    }
    std::sort(crossings.begin(), crossings.end());
    double width = 0.0;
    for (std::size_t c = 0; c + 1 < crossings.size(); c += 2) width += crossings[c + 1] - crossings[c];
    smallest = std::min(smallest, width);
  }
  return smallest;
}

void TensionExperiment::assemble(System& system, const Specimen& specimen) {
  Vec2 lo, hi;
  outlineBounds(specimen.outline, &lo, &hi);
  const double grip = gripLength(parameters_);
  crossSection_ = smallestCrossSection(specimen.outline, lo.y + grip, hi.y - grip);
  freeLength_ = hi.y - lo.y - 2.0 * grip;
  // The grips' jaws: drawn outside the specimen, a grip length deep and as wide as the specimen;
  // they touch only the particles they hold (whose contacts with them are internal to the grip).
  const auto jaw = [&](double face, bool below) {
    const double y0 = below ? face - grip : face, y1 = below ? face : face + grip;
    return axisAlignedBox({lo.x, y0}, {hi.x, y1});
  };
  system.bodies = loadingPair(kLowerGrip, jaw(lo.y, true), kUpperGrip, jaw(hi.y, false), {0.0, parameters_.loading.velocity});
  std::vector<std::uint32_t> bottom, top;
  for (std::uint32_t i = 0; i < system.particleCount(); ++i) {
    const double y = system.initialPosition[i].y;
    if (y < lo.y + grip) bottom.push_back(i);
    else if (y > hi.y - grip) top.push_back(i);
  }
  for (const std::vector<std::uint32_t>* held : {&bottom, &top}) {
    if (held->empty()) {
      throw SpecimenError("loading.grip_length: " + formatRoundTrip(grip) + " m holds no particle at the " +
                          (held == &bottom ? "lower" : "upper") +
                          " end of the specimen (a grip holds the particles whose centroids lie within it): "
                          "use at least the particle size, " + formatRoundTrip(parameters_.specimen.particleSize) + " m");
    }
  }
  gripParticles(system, 0, bottom);
  gripParticles(system, 1, top);
  updateBodyControls(system);
}

void TensionExperiment::measure(const System& s, const MeasurementContext&, std::span<const double> intervalMeans,
                                std::span<double> row) const {
  const double loadUpper = intervalMeans[0], loadLower = intervalMeans[1];
  const double load = 0.5 * (loadUpper + loadLower);
  const double travel = s.bodies[pair_.upper].displacement.y;
  const double values[] = {s.time,
                           travel,
                           load,
                           load / (crossSection_ * s.thickness),
                           travel / freeLength_,
                           static_cast<double>(s.breaks.size()),
                           kineticEnergy(s),
                           static_cast<double>(s.workspace().contacts.activeCount),
                           static_cast<double>(s.stepCount),
                           loadUpper,
                           loadLower};
  std::copy(std::begin(values), std::end(values), row.begin());
}

bool TensionExperiment::separated(const System& s) const {
  return !s.breaks.empty() &&
         !connectivity_.joined(s, s.bodies[pair_.lower].gripped, s.bodies[pair_.upper].gripped);
}

}  // namespace polycrack
