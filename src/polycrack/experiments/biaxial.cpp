#include "polycrack/experiments/biaxial.hpp"

#include <algorithm>
#include <cmath>

#include "polycrack/experiments/channels.hpp"
#include "polycrack/sim/body_control.hpp"
#include "polycrack/specimen/outline.hpp"

namespace polycrack {

std::vector<Channel> biaxialChannels() {
  return {
      {channel::kTime, "time [s]"},
      {channel::kDisplacement, "upper platen travel, downwards positive [m]"},
      {channel::kLoad, "(load_upper_N + load_lower_N) / 2, the axial load, compression positive [N]"},
      {channel::kStress, "axial stress load / (width * thickness), compression positive [Pa]"},
      {channel::kStressLat, "lateral stress (load_left_N + load_right_N) / 2 / (height * thickness), compression positive [Pa]"},
      {channel::kStrainLong, "longitudinal band gauge, negative in compression [-]"},
      {channel::kStrainLat, "lateral band gauge, tension positive [-]"},
      {channel::kBrokenBars, "bonds broken since the start [count]"},
      {channel::kKineticEnergy, "kinetic energy of the particles [J]"},
      {channel::kContacts, "active particle-particle and particle-body contacts [count]"},
      {channel::kStep, "time steps since the start [count]"},
      {channel::kLoadUpper, "interval mean of the upper platen's axial force, compression positive [N]"},
      {channel::kLoadLower, "interval mean of the lower platen's axial force, compression positive [N]"},
      {channel::kLoadLeft, "interval mean of the left platen's axial force, compression positive [N]"},
      {channel::kLoadRight, "interval mean of the right platen's axial force, compression positive [N]"},
  };
}

ServoControl confiningServo(double stiffness, double crossing, double modulus, double density, double loadingVelocity) {
  const double tau = 0.25 * crossing / std::sqrt(modulus / density);
  ServoControl servo;
  servo.gain = servoGain(stiffness, tau);
  servo.maxSpeed = 100.0 * loadingVelocity;
  servo.filterTime = 0.05 * tau;
  return servo;
}

void BiaxialExperiment::assemble(System& system, const Specimen& specimen) {
  Vec2 lo, hi;
  outlineBounds(specimen.outline, &lo, &hi);
  width_ = hi.x - lo.x;
  height_ = hi.y - lo.y;
  // Axial platens as wide as the specimen and its lateral platens together (the specimen may
  // shorten under them), lateral platens as high as the specimen: the bodies never touch each
  // other's particles at the corners more than a real platen set does.
  const double t = 0.5 * std::min(width_, height_);
  system.bodies = loadingPair(kLowerPlaten, axisAlignedBox({lo.x - t, lo.y - t}, {hi.x + t, lo.y}), kUpperPlaten,
                              axisAlignedBox({lo.x - t, hi.y}, {hi.x + t, hi.y + t}), {0.0, -parameters_.loading.velocity});
  Body left, right;
  left.name = kLeftPlaten;
  left.polygon = axisAlignedBox({lo.x - t, lo.y}, {lo.x, hi.y});
  left.axis = {1.0, 0.0};
  right.name = kRightPlaten;
  right.polygon = axisAlignedBox({hi.x, lo.y}, {hi.x + t, hi.y});
  right.axis = {-1.0, 0.0};
  // The servos (model/body.hpp): the specimen's lateral stiffness k = E h d / w with E about
  // bonds.stiffness (the calibrated modulus is within a few per cent of it, docs/calibration.md);
  // the force relaxes with tau = a quarter of the time an elastic wave needs to cross the
  // specimen (some forty time steps at a = 4 mm), so that it follows a proportional target that
  // rises over some fifty transit times to about 1 % (lag / time to the peak); the filter takes a
  // twentieth of tau against the contacts' rattle (on the platens' own force and on the upper
  // platen's that they follow alike), and the speed cap, a hundred times the loading speed, lets
  // the platens follow the jumps of the specimen's width when cracks open. Measured
  // (tests/physics/biaxial_servo_test.cpp): the ratio within 1.80 % from a tenth of the peak to the
  // peak; a quicker servo (tau / 2.5) or a longer filter (tau / 5) follow worse (2.38 %, 1.85 %).
  const double modulus = parameters_.bonds.model == BondModel::None ? parameters_.material.contactStiffness
                                                                   : parameters_.bonds.stiffness;
  const double stiffness = modulus * height_ * system.thickness / width_;
  for (Body* lateral : {&left, &right}) {
    ServoControl& servo = lateral->control.servo;
    lateral->control.kind = BodyControlKind::Servo;
    servo = confiningServo(stiffness, width_, modulus, parameters_.material.density, parameters_.loading.velocity);
    if (parameters_.loading.lateralPressure > 0.0) {
      servo.targetForce = parameters_.loading.lateralPressure * height_ * system.thickness;
    } else {
      // sigma_lat = alpha sigma_ax: F_lat / (h d) = alpha F_ax / (w d).
      servo.follow = static_cast<std::int32_t>(kUpper);
      servo.followRatio = parameters_.loading.stressRatio * height_ / width_;
    }
  }
  system.bodies.push_back(left);
  system.bodies.push_back(right);
  for (Body& platen : system.bodies) {
    platen.friction = parameters_.loading.platenFriction;
    platen.shearStiffness = parameters_.loading.platenShearStiffness;
  }
  // A constant confinement first: the axial platen waits until it is reached (afterRow).
  if (parameters_.loading.lateralPressure > 0.0) system.bodies[kUpper].control.velocity = {};
  updateBodyControls(system);
  const double band = std::max(2.0 * parameters_.specimen.particleSize, 0.05 * std::min(width_, height_));
  gauges_ = makeGaugeBands(system, lo, hi, band);
}

double BiaxialExperiment::defaultMaxStrain() const {
  const bool confined = parameters_.loading.stressRatio > 0.0 || parameters_.loading.lateralPressure > 0.0;
  return confined ? kConfinedMaxStrain : 0.0;
}

void BiaxialExperiment::sampleInterval(const System& s, std::span<double> values) const {
  values[0] = s.bodies[kUpper].axialForce();
  values[1] = s.bodies[kLower].axialForce();
  values[2] = s.bodies[kLeft].axialForce();
  values[3] = s.bodies[kRight].axialForce();
}

double BiaxialExperiment::instantaneousLoad(const System& s) const {
  return 0.5 * (s.bodies[kUpper].axialForce() + s.bodies[kLower].axialForce());
}

void BiaxialExperiment::measure(const System& s, const MeasurementContext&, std::span<const double> intervalMeans,
                                std::span<double> row) const {
  const double load = 0.5 * (intervalMeans[0] + intervalMeans[1]);
  const double lateral = 0.5 * (intervalMeans[2] + intervalMeans[3]);
  const GaugeStrains g = measureGauges(s, gauges_);
  const double values[] = {s.time,
                           -s.bodies[kUpper].displacement.y,
                           load,
                           load / (width_ * s.thickness),
                           lateral / (height_ * s.thickness),
                           g.longitudinal,
                           g.lateral,
                           static_cast<double>(s.breaks.size()),
                           kineticEnergy(s),
                           static_cast<double>(s.workspace().contacts.activeCount),
                           static_cast<double>(s.stepCount),
                           intervalMeans[0],
                           intervalMeans[1],
                           intervalMeans[2],
                           intervalMeans[3]};
  std::copy(std::begin(values), std::end(values), row.begin());
}

void BiaxialExperiment::afterRow(SystemState& s, const Series& series) {
  Body& upper = s.bodies[kUpper];
  if (parameters_.loading.lateralPressure <= 0.0 || upper.control.velocity.y != 0.0) return;
  const double p = parameters_.loading.lateralPressure;
  if (std::abs(series.last(channel::kStressLat) - p) <= kConfinementTolerance * p) {
    upper.control.velocity = {0.0, -parameters_.loading.velocity};
  }
}

}  // namespace polycrack
