#include "polycrack/experiments/brazilian.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "polycrack/experiments/channels.hpp"
#include "polycrack/sim/body_control.hpp"
#include "polycrack/specimen/outline.hpp"

namespace polycrack {

std::vector<Channel> brazilianChannels() {
  return {
      {channel::kTime, "time [s]"},
      {channel::kDisplacement, "upper strip travel, downwards positive [m]"},
      {channel::kLoad, "(load_upper_N + load_lower_N) / 2, compression positive [N]"},
      {channel::kStress, "splitting tensile stress 2 P / (pi D d) of the load P [Pa]"},
      {channel::kBrokenBars, "bonds broken since the start [count]"},
      {channel::kKineticEnergy, "kinetic energy of the particles [J]"},
      {channel::kContacts, "active particle-particle and particle-body contacts [count]"},
      {channel::kStep, "time steps since the start [count]"},
      {channel::kLoadUpper, "interval mean of the upper strip's axial force, compression positive [N]"},
      {channel::kLoadLower, "interval mean of the lower strip's axial force, compression positive [N]"},
      {channel::kSigmaXxCentre,
       "mean RVE stress sigma_xx across the central half of the loaded diameter, tension positive [Pa]; NaN when none"},
  };
}

double stripWidth(const SimulationParameters& p) {
  return p.loading.stripWidth > 0.0 ? p.loading.stripWidth : p.specimen.diameter / 15.0;
}

void BrazilianExperiment::assemble(System& system, const Specimen& specimen) {
  Vec2 lo, hi;
  outlineBounds(specimen.outline, &lo, &hi);
  const double diameter = hi.y - lo.y, xCentre = 0.5 * (lo.x + hi.x), yCentre = 0.5 * (lo.y + hi.y);
  const double b = stripWidth(parameters_), depth = 0.25 * diameter;
  // The strips: b wide and D / 4 deep, their faces on the disc's lowest and highest points.
  const auto strip = [&](double face, bool below) {
    const double y0 = below ? face - depth : face, y1 = below ? face : face + depth;
    return axisAlignedBox({xCentre - 0.5 * b, y0}, {xCentre + 0.5 * b, y1});
  };
  system.bodies = loadingPair(kLowerStrip, strip(lo.y, true), kUpperStrip, strip(hi.y, false),
                             {0.0, -parameters_.loading.velocity});
  for (Body& body : system.bodies) {
    body.friction = parameters_.loading.platenFriction;
    body.shearStiffness = parameters_.loading.platenShearStiffness;
  }
  updateBodyControls(system);
  const double a = parameters_.specimen.particleSize;
  for (std::uint32_t i = 0; i < system.particleCount(); ++i) {
    const Vec2 x = system.initialPosition[i];
    if (std::abs(x.x - xCentre) < a && std::abs(x.y - yCentre) < 0.25 * diameter) diameterParticles_.push_back(i);
  }
}

void BrazilianExperiment::measure(const System& s, const MeasurementContext& context,
                                  std::span<const double> intervalMeans, std::span<double> row) const {
  const double loadUpper = intervalMeans[0], loadLower = intervalMeans[1];
  const double load = 0.5 * (loadUpper + loadLower);
  const double diameter = parameters_.specimen.diameter;
  double sigma = 0.0;
  std::size_t count = 0;
  for (std::uint32_t i : diameterParticles_) {
    const double v = context.fields.stressXx[i];
    if (!std::isfinite(v)) continue;
    sigma += v;
    ++count;
  }
  const double values[] = {s.time,
                           -s.bodies[pair_.upper].displacement.y,
                           load,
                           2.0 * load / (std::numbers::pi * diameter * s.thickness),
                           static_cast<double>(s.breaks.size()),
                           kineticEnergy(s),
                           static_cast<double>(s.workspace().contacts.activeCount),
                           static_cast<double>(s.stepCount),
                           loadUpper,
                           loadLower,
                           count > 0 ? sigma / static_cast<double>(count) : std::nan("")};
  std::copy(std::begin(values), std::end(values), row.begin());
}

}  // namespace polycrack
