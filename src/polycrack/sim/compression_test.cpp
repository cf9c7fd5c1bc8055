#include "polycrack/sim/compression_test.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "polycrack/sim/body_control.hpp"
#include "polycrack/sim/energy_balance.hpp"
#include "polycrack/sim/step.hpp"
#include "polycrack/sim/system_builder.hpp"
#include "polycrack/sim/time_step.hpp"

namespace polycrack {

const char* endReasonName(EndReason reason) {
  switch (reason) {
    case EndReason::Running: return "running";
    case EndReason::Collapse: return "collapse";
    case EndReason::MaxDisplacement: return "max_displacement";
    case EndReason::MaxSteps: return "max_steps";
    case EndReason::Unstable: return "unstable";
  }
  return "unknown";
}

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
      {channel::kStrainRatioRve, "-<eps_xx> / <eps_yy> of the RVE strains over the central gauge region [-], NaN when none"},
      {channel::kLoadUpper, "interval mean of the particles' force on the upper platen, upwards [N]"},
  };
}

namespace {

// Platen: a rectangle three specimen widths wide (the specimen may spread sideways) and half a
// specimen height thick, its inner face on the line y = face.
ConvexPolygon platenPolygon(double xCentre, double width, double face, double thickness, bool below) {
  const double x0 = xCentre - 1.5 * width, x1 = xCentre + 1.5 * width;
  const double y0 = below ? face - thickness : face, y1 = below ? face : face + thickness;
  ConvexPolygon p;
  p.push({x0, y0});
  p.push({x1, y0});
  p.push({x1, y1});
  p.push({x0, y1});
  return p;
}

}  // namespace

CompressionTest::CompressionTest(const SimulationParameters& parameters, const Specimen& specimen)
    : parameters_(parameters), system_(buildSystem(specimen, parameters)), series_(compressionChannels()) {
  Vec2 lo = specimen.outline[0], hi = specimen.outline[0];
  for (const Vec2& v : specimen.outline) {
    lo.x = std::min(lo.x, v.x); lo.y = std::min(lo.y, v.y);
    hi.x = std::max(hi.x, v.x); hi.y = std::max(hi.y, v.y);
  }
  width_ = hi.x - lo.x;
  initialHeight_ = hi.y - lo.y;
  const double xCentre = 0.5 * (lo.x + hi.x);
  const double platenThickness = 0.5 * initialHeight_;
  // The rig: a fixed lower platen and an upper platen at the prescribed speed (sim/body.hpp).
  Body lower, upper;
  lower.name = "lower_platen";
  lower.polygon = platenPolygon(xCentre, width_, lo.y, platenThickness, true);
  lower.axis = {0.0, 1.0};
  lower.control.kind = BodyControlKind::Fixed;
  upper.name = "upper_platen";
  upper.polygon = platenPolygon(xCentre, width_, hi.y, platenThickness, false);
  upper.axis = {0.0, -1.0};
  upper.control.kind = BodyControlKind::Velocity;
  upper.control.velocity = {0.0, -parameters.loading.velocity};
  for (Body* platen : {&lower, &upper}) {
    platen->friction = parameters.loading.platenFriction;
    platen->shearStiffness = parameters.loading.platenShearStiffness;
  }
  system_.bodies = {lower, upper};
  updateBodyControls(system_);
  // Gauge bands two particle sizes deep (at least 5 % of the specimen size).
  const double band = std::max(2.0 * parameters.specimen.particleSize, 0.05 * std::min(width_, initialHeight_));
  gauges_ = makeGaugeBands(system_, lo, hi, band);
  rve_ = RveAnalysis(system_, specimen.outline, rveRadius(parameters));
  rveGauge_ = centralParticles(system_, lo, hi, 0.5);
  reactionBefore_.resize(system_.bodies.size());
  displacementBefore_.resize(system_.bodies.size());
  system_.timeStep = stableTimeStep(system_, parameters.run.timeStepSafety);
  computeForces(system_);
  rve_.evaluate(system_, &fields_);
}

StateSnapshot CompressionTest::snapshot(const std::string& label) const {
  StateSnapshot s;
  s.label = label;
  s.step = system_.stepCount;
  s.time = system_.time;
  s.load = series_.empty() ? instantaneousLoad() : series_.last(channel::kLoad);
  s.position = system_.position;
  s.angle = system_.angle;
  s.velocity = system_.velocity;
  s.angularVelocity = system_.angularVelocity;
  s.broken = system_.bonds.broken;
  for (const Body& w : system_.bodies) s.platens.push_back(w.polygon);
  s.fields = fields_;
  return s;
}

double CompressionTest::instantaneousLoad() const {
  return 0.5 * (system_.bodies[wallUpper()].reaction.y - system_.bodies[wallLower()].reaction.y);
}

void CompressionTest::measure(double loadUpper, double loadLower) {
  const System& s = system_;
  const double displacement = -s.bodies[wallUpper()].displacement.y;
  const double load = 0.5 * (loadUpper + loadLower);
  const GaugeStrains g = measureGauges(s, gauges_);
  // In the order of compressionChannels().
  const double row[] = {s.time,
                        displacement,
                        load,
                        load / (width_ * s.thickness),
                        g.longitudinal,
                        g.lateral,
                        g.ratio,
                        static_cast<double>(s.breaks.size()),
                        kineticEnergy(s),
                        static_cast<double>(s.contacts.activeCount),
                        static_cast<double>(s.stepCount),
                        loadLower,
                        -displacement / initialHeight_,
                        rveStrainRatio(fields_, rveGauge_),
                        loadUpper};
  series_.append(row);
}

bool CompressionTest::checkStability() {
  const System& s = system_;
  char buffer[400];
  for (std::uint32_t i = 0; i < s.particleCount(); ++i) {
    const bool finite = std::isfinite(s.position[i].x) && std::isfinite(s.position[i].y) &&
                        std::isfinite(s.velocity[i].x) && std::isfinite(s.velocity[i].y) &&
                        std::isfinite(s.angularVelocity[i]);
    if (!finite) {
      std::snprintf(buffer, sizeof buffer,
                    "particle %u has a non-finite position or velocity at step %lld: reduce "
                    "run.time_step_safety (now %g) or material.contact_stiffness / bonds.stiffness",
                    i, static_cast<long long>(s.stepCount), parameters_.run.timeStepSafety);
      instability_ = {s.stepCount, i, buffer};
      return false;
    }
  }
  // Runaway kinetic energy: far above the energy put in (energy_balance.hpp).
  const double kinetic = kineticEnergy(s);
  const double startFloor = 0.5 * totalMass(s) * parameters_.loading.velocity * parameters_.loading.velocity;
  const double input = platenWork_ + externalLoadWork(s);
  if (!(kinetic <= kMaxKineticEnergyRatio * (std::max(input, 0.0) + startFloor))) {
    double speed = 0.0;
    const std::uint32_t i = mostEnergeticParticle(s, &speed);
    std::snprintf(buffer, sizeof buffer,
                  "kinetic energy %.3g J exceeds %g x the energy put in (%.3g J) at step %lld, particle %u the "
                  "fastest (%.3g m/s): reduce run.time_step_safety (now %g), or raise material.normal_damping / "
                  "bonds.damping",
                  kinetic, kMaxKineticEnergyRatio, std::max(input, 0.0) + startFloor, static_cast<long long>(s.stepCount),
                  i, speed, parameters_.run.timeStepSafety);
    instability_ = {s.stepCount, i, buffer};
    return false;
  }
  // Runaway overlap: any contact deeper than kMaxOverlapFraction of the smaller particle.
  const auto tooDeep = [&](double area, std::uint32_t i, double smallerArea) {
    if (area <= kMaxOverlapFraction * smallerArea) return false;
    std::snprintf(buffer, sizeof buffer,
                  "particle %u overlaps by %.0f %% of its area at step %lld (limit %.0f %%): reduce "
                  "run.time_step_safety (now %g) or loading.velocity, or raise material.normal_damping",
                  i, 100.0 * area / smallerArea, static_cast<long long>(s.stepCount), 100.0 * kMaxOverlapFraction,
                  parameters_.run.timeStepSafety);
    instability_ = {s.stepCount, i, buffer};
    return true;
  };
  const auto& pairs = s.contacts.particlePairs;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (!pairs[k].active) continue;
    const std::uint32_t i = s.candidates.first[k], j = s.candidates.second[k];
    const std::uint32_t smaller = s.shape[i].area < s.shape[j].area ? i : j;
    if (tooDeep(pairs[k].area, smaller, s.shape[smaller].area)) return false;
  }
  const auto& wallPairs = s.contacts.wallPairs;
  for (std::size_t k = 0; k < wallPairs.size(); ++k) {
    if (!wallPairs[k].active) continue;
    const std::uint32_t i = s.contacts.wallCandidates.particle[k];
    if (tooDeep(wallPairs[k].area, i, s.shape[i].area)) return false;
  }
  return true;
}

double CompressionTest::progress() const {
  if (series_.empty()) return 0.0;
  double p = std::max(series_.last(channel::kDisplacement) / parameters_.run.maxDisplacement,
                      series_.last(channel::kStep) / static_cast<double>(parameters_.run.maxSteps));
  const double peakLoad = atPeak(channel::kLoad);
  if (peakLoad > 0.0 && peakRow_ + 1 < series_.rowCount()) {
    // Past the peak: the load falls from the peak towards end_load_fraction of it.
    const double fall = (peakLoad - series_.last(channel::kLoad)) / ((1.0 - parameters_.run.endLoadFraction) * peakLoad);
    p = std::max(p, std::clamp(fall, 0.0, 1.0));
  }
  return std::clamp(p, 0.0, 1.0);
}

bool CompressionTest::advance() {
  if (endReason_ != EndReason::Running) return false;
  const RunParameters& run = parameters_.run;
  const std::int64_t steps = std::min(parameters_.output.every, run.maxSteps - system_.stepCount);
  // The platens' loads summed over the interval (a load cell's average; docs/model.md section 7).
  double upperSum = 0.0, lowerSum = 0.0;
  for (std::int64_t n = 0; n < steps; ++n) {
    const std::size_t breaksBefore = system_.breaks.size();
    for (std::size_t b = 0; b < system_.bodies.size(); ++b) {
      reactionBefore_[b] = system_.bodies[b].reaction;
      displacementBefore_[b] = system_.bodies[b].displacement;
    }
    step(system_);
    for (std::size_t b = 0; b < system_.bodies.size(); ++b) {
      const Body& body = system_.bodies[b];
      platenWork_ += wallStepWork(reactionBefore_[b], body.reaction, displacementBefore_[b], body.displacement);
    }
    upperSum += system_.bodies[wallUpper()].reaction.y;
    lowerSum -= system_.bodies[wallLower()].reaction.y;
    // Breaks of this step happened under the load of this step.
    for (std::size_t b = breaksBefore; b < system_.breaks.size(); ++b) system_.breaks[b].load = instantaneousLoad();
  }
  if (!checkStability()) {
    endReason_ = EndReason::Unstable;
    return false;
  }
  rve_.evaluate(system_, &fields_);
  const double stepsInInterval = static_cast<double>(steps);
  measure(upperSum / stepsInInterval, lowerSum / stepsInInterval);
  const std::size_t rowIndex = series_.rowCount() - 1;
  const std::size_t loadChannel = series_.channel(channel::kLoad);
  const double load = series_.at(rowIndex, loadChannel);
  if (rowIndex == 0 || load > series_.at(peakRow_, loadChannel)) {
    peakRow_ = rowIndex;
    peakSnapshot_ = snapshot("peak");
    postPeakSnapshot_ = {};
  }
  const double peakLoad = series_.at(peakRow_, loadChannel);
  const bool pastPeak = rowIndex > peakRow_ && peakLoad > 0.0;
  if (pastPeak && !postPeakSnapshot_.valid() && load < kPostPeakFraction * peakLoad) {
    postPeakSnapshot_ = snapshot("post-peak");
  }
  // Collapse: past the peak, below end_load_fraction of it, and damaged (a load dip from a
  // stress wave before any bond has broken is not a collapse).
  const bool damaged = system_.bonds.size() == 0 || !system_.breaks.empty();
  if (pastPeak && damaged && load < run.endLoadFraction * peakLoad) {
    endReason_ = EndReason::Collapse;
  } else if (series_.at(rowIndex, channel::kDisplacement) >= run.maxDisplacement) {
    endReason_ = EndReason::MaxDisplacement;
  } else if (system_.stepCount >= run.maxSteps) {
    endReason_ = EndReason::MaxSteps;
  }
  return endReason_ == EndReason::Running;
}

}  // namespace polycrack
