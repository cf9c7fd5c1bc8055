#include "polycrack/experiments/bending.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "polycrack/experiments/channels.hpp"
#include "polycrack/sim/body_control.hpp"
#include "polycrack/specimen/outline.hpp"

namespace polycrack {
namespace {

// A rigid half-cylinder of radius r: the half-disc about `centre` on the side `up` (the support's
// upper half, its top at centre + r e_y) or below it (the nose's lower half), a convex polygon of
// kRollerSides edges on the arc plus the flat diameter, CCW.
ConvexPolygon halfCylinder(Vec2 centre, double radius, bool up) {
  constexpr int sides = BendingExperiment::kRollerSides;
  static_assert(sides % 2 == 0 && sides + 1 <= kMaxPolygonVertices, "a vertex at the apex; the polygon must fit");
  ConvexPolygon polygon;
  for (int k = 0; k <= sides; ++k) {
    const double angle = (up ? 0.0 : std::numbers::pi) + std::numbers::pi * k / sides;
    polygon.push({centre.x + radius * std::cos(angle), centre.y + radius * std::sin(angle)});
  }
  return polygon;
}

}  // namespace

std::vector<Channel> bendingChannels() {
  return {
      {channel::kTime, "time [s]"},
      {channel::kDisplacement, "loading nose travel, downwards positive [m]"},
      {channel::kLoad, "(load_nose_N + load_supports_N) / 2, compression positive [N]"},
      {channel::kStress, "flexural stress 3 P S / (2 d (h - a0)^2) of the load P [Pa]"},
      {channel::kDeflection, "loading nose travel, downwards positive [m] (the load-point deflection)"},
      {channel::kCmod, "crack mouth opening: change of the straight distance between the notch's lower corners [m]"},
      {channel::kBrokenBars, "bonds broken since the start [count]"},
      {channel::kKineticEnergy, "kinetic energy of the particles [J]"},
      {channel::kContacts, "active particle-particle and particle-body contacts [count]"},
      {channel::kStep, "time steps since the start [count]"},
      {channel::kLoadNose, "interval mean of the loading nose's axial force, compression positive [N]"},
      {channel::kLoadSupports, "interval mean of the two supports' axial forces, summed, compression positive [N]"},
  };
}

double supportSpan(const SimulationParameters& p) {
  return p.loading.span > 0.0 ? p.loading.span : 0.8 * p.specimen.width;
}

double rollerRadius(const SimulationParameters& p) {
  return p.loading.rollerRadius > 0.0 ? p.loading.rollerRadius : 2.0 * p.specimen.particleSize;
}

double fractureEnergy(std::span<const double> deflection, std::span<const double> load, double ligamentArea,
                      double* tail) {
  double work = 0.0, previousDeflection = 0.0, previousLoad = 0.0;
  for (std::size_t r = 0; r < deflection.size(); ++r) {
    work += 0.5 * (load[r] + previousLoad) * (deflection[r] - previousDeflection);
    previousDeflection = deflection[r];
    previousLoad = load[r];
  }
  if (tail != nullptr) *tail = std::max(previousLoad, 0.0) * previousDeflection / ligamentArea;
  return work / ligamentArea;
}

Vec2 BendingExperiment::MaterialPoint::at(const System& s) const {
  return s.position[particle] + Rotation::fromAngle(s.angle[particle]).apply(offset);
}

void BendingExperiment::assemble(System& system, const Specimen& specimen) {
  Vec2 lo, hi;
  outlineBounds(specimen.outline, &lo, &hi);
  const double xMid = 0.5 * (lo.x + hi.x), a = parameters_.specimen.particleSize;
  const double radius = rollerRadius(parameters_);
  span_ = supportSpan(parameters_);
  ligament_ = hi.y - lo.y - parameters_.specimen.notchDepth;
  const auto roller = [&](const char* name, double x, bool support) {
    Body body;
    body.name = name;
    body.polygon = halfCylinder({x, support ? lo.y - radius : hi.y + radius}, radius, support);
    body.axis = {0.0, support ? 1.0 : -1.0};
    body.control.kind = support ? BodyControlKind::Fixed : BodyControlKind::Velocity;
    if (!support) body.control.velocity = {0.0, -parameters_.loading.velocity};
    body.friction = parameters_.loading.platenFriction;
    body.shearStiffness = parameters_.loading.platenShearStiffness;
    return body;
  };
  system.bodies = {roller(kLeftSupport, xMid - 0.5 * span_, true), roller(kRightSupport, xMid + 0.5 * span_, true),
                   roller(kNose, xMid, false)};
  updateBodyControls(system);

  // The crack mouth: the notch's lower corners, or a gauge of one particle size about mid-span.
  const double mouthWidth = parameters_.specimen.notchDepth > 0.0 ? notchWidth(parameters_.specimen) : a;
  const auto materialPoint = [&](Vec2 point, bool left) {
    MaterialPoint nearest;
    double best = std::numeric_limits<double>::infinity();
    for (std::uint32_t i = 0; i < system.particleCount(); ++i) {
      const Vec2 x = system.initialPosition[i];
      if ((x.x < xMid) != left) continue;
      const double d = length(x - point);
      if (d < best) {
        best = d;
        nearest.particle = i;
        nearest.offset = Rotation::fromAngle(-system.angle[i]).apply(point - system.position[i]);
      }
    }
    return nearest;
  };
  mouthLeft_ = materialPoint({xMid - 0.5 * mouthWidth, lo.y}, true);
  mouthRight_ = materialPoint({xMid + 0.5 * mouthWidth, lo.y}, false);
  gaugeLength_ = length(mouthRight_.at(system) - mouthLeft_.at(system));
}

void BendingExperiment::sampleInterval(const System& s, std::span<double> values) const {
  values[0] = s.bodies[kNoseBody].axialForce();
  values[1] = s.bodies[kLeft].axialForce() + s.bodies[kRight].axialForce();
}

double BendingExperiment::instantaneousLoad(const System& s) const {
  return 0.5 * (s.bodies[kNoseBody].axialForce() + s.bodies[kLeft].axialForce() + s.bodies[kRight].axialForce());
}

double BendingExperiment::crackMouthOpening(const System& s) const {
  return length(mouthRight_.at(s) - mouthLeft_.at(s)) - gaugeLength_;
}

void BendingExperiment::measure(const System& s, const MeasurementContext&, std::span<const double> intervalMeans,
                                std::span<double> row) const {
  const double loadNose = intervalMeans[0], loadSupports = intervalMeans[1];
  const double load = 0.5 * (loadNose + loadSupports);
  const double deflection = -s.bodies[kNoseBody].displacement.y;
  const double values[] = {s.time,
                           deflection,
                           load,
                           3.0 * load * span_ / (2.0 * s.thickness * ligament_ * ligament_),
                           deflection,
                           crackMouthOpening(s),
                           static_cast<double>(s.breaks.size()),
                           kineticEnergy(s),
                           static_cast<double>(s.workspace().contacts.activeCount),
                           static_cast<double>(s.stepCount),
                           loadNose,
                           loadSupports};
  std::copy(std::begin(values), std::end(values), row.begin());
}

std::vector<SummaryFigure> BendingExperiment::summaryFigures(const Series& series) const {
  std::vector<double> deflection(series.rowCount()), load(series.rowCount());
  for (std::size_t r = 0; r < series.rowCount(); ++r) {
    deflection[r] = series.at(r, channel::kDeflection);
    load[r] = series.at(r, channel::kLoad);
  }
  double tail = 0.0;
  const double energy = fractureEnergy(deflection, load, parameters_.specimen.thickness * ligament_, &tail);
  return {{"fracture_energy_J_m2", energy}, {"fracture_energy_tail_J_m2", tail}, {"ligament_m", ligament_},
          {"span_m", span_}};
}

}  // namespace polycrack
