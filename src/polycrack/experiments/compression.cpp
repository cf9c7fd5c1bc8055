#include "polycrack/experiments/compression.hpp"

#include <algorithm>

#include "polycrack/experiments/channels.hpp"
#include "polycrack/sim/body_control.hpp"
#include "polycrack/specimen/outline.hpp"

namespace polycrack {

std::vector<Channel> compressionChannels() {
  return {
      {channel::kTime, "time [s]"},
      {channel::kDisplacement, "upper platen travel, downwards positive [m]"},
      {channel::kLoad, "(load_upper_N + load_lower_N) / 2, compression positive [N]"},
      {channel::kStress, "load / (specimen width * thickness), compression positive [Pa]"},
      {channel::kStrainLong, "longitudinal band gauge, negative in compression [-]"},
      {channel::kStrainLat, "lateral band gauge [-]"},
      {channel::kStrainRatio, "-strain_lat / strain_long [-]"},
      {channel::kBrokenBars, "bonds broken since the start [count]"},
      {channel::kKineticEnergy, "kinetic energy of the particles [J]"},
      {channel::kContacts, "active particle-particle and particle-body contacts [count]"},
      {channel::kStep, "time steps since the start [count]"},
      {channel::kLoadLower, "interval mean of the particles' force on the lower platen, downwards [N]"},
      {channel::kStrainLongPlaten, "-displacement / initial height [-]"},
      {channel::kStrainRatioRve,
       "-<eps_xx> / <eps_yy> of the RVE strains over the central gauge region [-], NaN when none"},
      {channel::kLoadUpper, "interval mean of the particles' force on the upper platen, upwards [N]"},
  };
}

namespace {

// Platen: a rectangle three specimen widths wide (the specimen may spread sideways) and half a
// specimen height thick, its inner face on the line y = face.
ConvexPolygon platenPolygon(double xCentre, double width, double face, double thickness, bool below) {
  const double x0 = xCentre - 1.5 * width, x1 = xCentre + 1.5 * width;
  const double y0 = below ? face - thickness : face, y1 = below ? face : face + thickness;
  return axisAlignedBox({x0, y0}, {x1, y1});
}

}  // namespace

void CompressionExperiment::assemble(System& system, const Specimen& specimen) {
  Vec2 lo, hi;
  outlineBounds(specimen.outline, &lo, &hi);
  width_ = hi.x - lo.x;
  initialHeight_ = hi.y - lo.y;
  const double xCentre = 0.5 * (lo.x + hi.x);
  const double platenThickness = 0.5 * initialHeight_;
  // The rig: a fixed lower platen and an upper platen at the prescribed speed (model/body.hpp).
  system.bodies = loadingPair(kLowerPlaten, platenPolygon(xCentre, width_, lo.y, platenThickness, true), kUpperPlaten,
                             platenPolygon(xCentre, width_, hi.y, platenThickness, false),
                             {0.0, -parameters_.loading.velocity});
  for (Body& platen : system.bodies) {
    platen.friction = parameters_.loading.platenFriction;
    platen.shearStiffness = parameters_.loading.platenShearStiffness;
  }
  updateBodyControls(system);
  // Gauge bands two particle sizes deep (at least 5 % of the specimen size).
  const double band = std::max(2.0 * parameters_.specimen.particleSize, 0.05 * std::min(width_, initialHeight_));
  gauges_ = makeGaugeBands(system, lo, hi, band);
}

void CompressionExperiment::sampleInterval(const System& system, std::span<double> values) const {
  values[0] = system.bodies[kUpper].reaction.y;   // the particles push the upper platen up
  values[1] = -system.bodies[kLower].reaction.y;  // and the lower one down
}

double CompressionExperiment::instantaneousLoad(const System& system) const {
  return 0.5 * (system.bodies[kUpper].reaction.y - system.bodies[kLower].reaction.y);
}

void CompressionExperiment::measure(const System& s, const MeasurementContext& context,
                                    std::span<const double> intervalMeans, std::span<double> row) const {
  const double loadUpper = intervalMeans[0], loadLower = intervalMeans[1];
  const double displacement = -s.bodies[kUpper].displacement.y;
  const double load = 0.5 * (loadUpper + loadLower);
  const GaugeStrains g = measureGauges(s, gauges_);
  // In the order of compressionChannels().
  const double values[] = {s.time,
                           displacement,
                           load,
                           load / (width_ * s.thickness),
                           g.longitudinal,
                           g.lateral,
                           g.ratio,
                           static_cast<double>(s.breaks.size()),
                           kineticEnergy(s),
                           static_cast<double>(s.workspace().contacts.activeCount),
                           static_cast<double>(s.stepCount),
                           loadLower,
                           -displacement / initialHeight_,
                           rveStrainRatio(context.fields, context.centralParticles),
                           loadUpper};
  std::copy(std::begin(values), std::end(values), row.begin());
}

}  // namespace polycrack
