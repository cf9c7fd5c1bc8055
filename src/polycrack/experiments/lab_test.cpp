#include "polycrack/experiments/lab_test.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "polycrack/experiments/loading_path.hpp"
#include "polycrack/sim/body_control.hpp"
#include "polycrack/sim/energy_balance.hpp"
#include "polycrack/sim/step.hpp"
#include "polycrack/sim/system_builder.hpp"
#include "polycrack/sim/time_step.hpp"
#include "polycrack/specimen/outline.hpp"

namespace polycrack {

namespace {

// The experiment's channels, with a loading path its segment and direction, and, last, those every
// test records.
std::vector<Channel> testChannels(const Experiment& experiment, const SimulationParameters& parameters) {
  std::vector<Channel> channels = experiment.channels();
  if (!parameters.loading.displacementPath.empty()) {
    channels.push_back({channel::kPathSegment,
                        "segment of loading.displacement_path: k < n towards target k, n after the last [count]"});
    channels.push_back({channel::kPathDirection, "+1 the travel grows (loading), -1 it shrinks (unloading) [-]"});
  }
  channels.push_back({channel::kAeEvents, "acoustic-emission events so far (docs/emission.md)"});
  channels.push_back({channel::kBValue,
                      "Aki's b-value of the last emission.b_window closed events, NaN while fewer (docs/emission.md)"});
  return channels;
}

}  // namespace

LabTest::LabTest(const SimulationParameters& parameters, const Specimen& specimen)
    : LabTest(parameters, specimen, makeExperiment(parameters)) {}

LabTest::LabTest(const SimulationParameters& parameters, const Specimen& specimen,
                 std::unique_ptr<Experiment> experiment)
    : parameters_(parameters),
      experiment_(std::move(experiment)),
      system_(buildSystem(specimen, parameters)),
      series_(testChannels(*experiment_, parameters)),
      emission_(emissionWindow(parameters)) {
  experiment_->assemble(system_, specimen);
  moving_ = experiment_->movingBody();
  reactionBefore_.resize(system_.bodies.size());
  displacementBefore_.resize(system_.bodies.size());
  intervalSample_.resize(experiment_->intervalQuantities());
  intervalSum_.resize(experiment_->intervalQuantities());
  row_.resize(series_.channelCount());
  Vec2 lo, hi;
  outlineBounds(specimen.outline, &lo, &hi);
  specimenHeight_ = hi.y - lo.y;
  rve_ = RveAnalysis(system_, specimen.outline, rveRadius(parameters));
  rveGauge_ = centralParticles(system_, lo, hi, 0.5);
  system_.timeStep = stableTimeStep(system_, parameters.run.timeStepSafety);
  computeForces(system_);
  rve_.evaluate(system_, &fields_);
}

std::size_t LabTest::bodyIndex(std::string_view name) const {
  for (std::size_t b = 0; b < system_.bodies.size(); ++b) {
    if (system_.bodies[b].name == name) return b;
  }
  throw std::out_of_range("the test has no body '" + std::string(name) + "'");
}

StateSnapshot LabTest::snapshot(const std::string& label) const {
  StateSnapshot s;
  s.label = label;
  s.step = system_.stepCount;
  s.time = system_.time;
  s.load = series_.empty() ? experiment_->instantaneousLoad(system_) : series_.last(channel::kLoad);
  s.position = system_.position;
  s.angle = system_.angle;
  s.velocity = system_.velocity;
  s.angularVelocity = system_.angularVelocity;
  s.broken = system_.bonds.broken;
  s.bodies = bodyPolygons(system_.bodies);
  s.fields = fields_;
  return s;
}

bool LabTest::checkStability() {
  const System& s = system_;
  char buffer[640];
  // Every per-particle state the step reads must be finite: the first particle that has a
  // non-finite one is named with each of its non-finite quantities and their values.
  const auto finite = [](Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); };
  for (std::uint32_t i = 0; i < s.particleCount(); ++i) {
    if (finite(s.position[i]) && std::isfinite(s.angle[i]) && finite(s.velocity[i]) &&
        std::isfinite(s.angularVelocity[i]) && finite(s.externalForce[i])) {
      continue;
    }
    char state[320] = "";
    std::size_t used = 0;
    const auto add = [&](const char* quantity, const char* value) {
      const int n = std::snprintf(state + used, sizeof state - used, "%s%s %s", used == 0 ? "" : ", ", quantity, value);
      used = std::min(sizeof state - 1, used + static_cast<std::size_t>(std::max(n, 0)));
    };
    char value[96];
    const auto addVector = [&](const char* quantity, Vec2 v, const char* unit) {
      if (finite(v)) return;
      std::snprintf(value, sizeof value, "(%g, %g) %s", v.x, v.y, unit);
      add(quantity, value);
    };
    const auto addScalar = [&](const char* quantity, double x, const char* unit) {
      if (std::isfinite(x)) return;
      std::snprintf(value, sizeof value, "%g %s", x, unit);
      add(quantity, value);
    };
    addVector("position", s.position[i], "m");
    addScalar("angle", s.angle[i], "rad");
    addVector("velocity", s.velocity[i], "m/s");
    addScalar("angular velocity", s.angularVelocity[i], "rad/s");
    addVector("point load", s.externalForce[i], "N");
    std::snprintf(buffer, sizeof buffer,
                  "particle %u has a non-finite %s at step %lld: reduce run.time_step_safety (now %g) or "
                  "material.contact_stiffness / bonds.stiffness",
                  i, state, static_cast<long long>(s.stepCount), parameters_.run.timeStepSafety);
    instability_ = {s.stepCount, i, buffer};
    return false;
  }
  // Runaway kinetic energy: far above the energy put in (energy_balance.hpp).
  const double kinetic = kineticEnergy(s);
  const double startFloor = 0.5 * totalMass(s) * parameters_.loading.velocity * parameters_.loading.velocity;
  const double input = bodyWork_ + externalLoadWork(s);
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
  // Runaway overlap: any contact deeper than kMaxOverlapFraction of the smaller particle, or of
  // kSliverReferenceArea a^2 where that particle is smaller (a sliver left by the cut along the
  // aggregates: a tiny piece's overlap with its bonded neighbour is a large share of its own area
  // at rest already, and says nothing of the step's stability).
  const double referenceFloor = kSliverReferenceArea * parameters_.specimen.particleSize * parameters_.specimen.particleSize;
  const auto tooDeep = [&](double area, std::uint32_t i, double smallerArea) {
    if (area <= kMaxOverlapFraction * std::max(smallerArea, referenceFloor)) return false;
    std::snprintf(buffer, sizeof buffer,
                  "particle %u overlaps by %.0f %% of its area at step %lld (limit %.0f %%): reduce "
                  "run.time_step_safety (now %g) or loading.velocity, or raise material.normal_damping",
                  i, 100.0 * area / smallerArea, static_cast<long long>(s.stepCount), 100.0 * kMaxOverlapFraction,
                  parameters_.run.timeStepSafety);
    instability_ = {s.stepCount, i, buffer};
    return true;
  };
  const auto& pairs = s.workspace().contacts.particlePairs;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (!pairs[k].active) continue;
    const std::uint32_t i = s.workspace().candidates.first[k], j = s.workspace().candidates.second[k];
    const std::uint32_t smaller = s.shape[i].area < s.shape[j].area ? i : j;
    if (tooDeep(pairs[k].area, smaller, s.shape[smaller].area)) return false;
  }
  const auto& bodyPairs = s.workspace().contacts.bodyPairs;
  for (std::size_t k = 0; k < bodyPairs.size(); ++k) {
    if (!bodyPairs[k].active) continue;
    const std::uint32_t i = s.workspace().contacts.bodyCandidates.particle[k];
    if (tooDeep(bodyPairs[k].area, i, s.shape[i].area)) return false;
  }
  return true;
}

double LabTest::maxStrain() const {
  return parameters_.run.maxStrain > 0.0 ? parameters_.run.maxStrain : experiment_->defaultMaxStrain();
}

void LabTest::steerAlongPath() {
  const std::vector<double>& path = parameters_.loading.displacementPath;
  Body& body = system_.bodies[moving_.body];
  // A body the experiment holds still is not steered (the biaxial test's axial platen until the
  // confinement is reached); the path never stops the body, so this holds only before it starts.
  if (body.control.velocity.x == 0.0 && body.control.velocity.y == 0.0) return;
  const double travel = dot(body.displacement, moving_.direction);
  const PathVelocity next =
      pathVelocity(path, pathSegment_, travel, parameters_.loading.velocity, system_.timeStep);
  pathSegment_ = next.segment;
  prescribeBodyVelocity(system_, moving_.body, next.speed * moving_.direction);
}

EndLimits LabTest::endLimits() const {
  const RunParameters& run = parameters_.run;
  return {run.endLoadFraction, maxStrain(), specimenHeight_, run.maxDisplacement, run.maxSteps};
}

TestCounts LabTest::counts() const {
  return {system_.particleCount(), system_.bonds.size(), system_.breaks.size(), system_.stepCount, system_.timeStep,
          system_.time};
}

double LabTest::progress() const { return runProgress(series_, watch_.peakRow, watch_.peaked, endLimits()); }

bool LabTest::advance() {
  if (endReason_ != EndReason::Running) return false;
  const RunParameters& run = parameters_.run;
  const std::int64_t steps = std::min(parameters_.output.every, run.maxSteps - system_.stepCount);
  const bool steered = !parameters_.loading.displacementPath.empty();
  // The experiment's interval quantities (the platens' loads) summed over the interval (a load
  // cell's average; docs/model.md section 7).
  std::fill(intervalSum_.begin(), intervalSum_.end(), 0.0);
  for (std::int64_t n = 0; n < steps; ++n) {
    const std::size_t breaksBefore = system_.breaks.size();
    for (std::size_t b = 0; b < system_.bodies.size(); ++b) {
      reactionBefore_[b] = system_.bodies[b].reaction;
      displacementBefore_[b] = system_.bodies[b].displacement;
    }
    if (steered) steerAlongPath();
    step(system_);
    for (std::size_t b = 0; b < system_.bodies.size(); ++b) {
      const Body& body = system_.bodies[b];
      bodyWork_ += bodyStepWork(reactionBefore_[b], body.reaction, displacementBefore_[b], body.displacement);
    }
    experiment_->sampleInterval(system_, intervalSample_);
    for (std::size_t q = 0; q < intervalSum_.size(); ++q) intervalSum_[q] += intervalSample_[q];
    // Breaks of this step happened under the load of this step.
    if (system_.breaks.size() > breaksBefore) {
      const double load = experiment_->instantaneousLoad(system_);
      for (std::size_t b = breaksBefore; b < system_.breaks.size(); ++b) system_.breaks[b].load = load;
    }
  }
  if (!checkStability()) {
    endReason_ = EndReason::Unstable;
    return false;
  }
  rve_.evaluate(system_, &fields_);
  const double stepsInInterval = static_cast<double>(steps);
  for (double& sum : intervalSum_) sum /= stepsInInterval;  // the interval means
  experiment_->measure(system_, MeasurementContext{fields_, rveGauge_}, intervalSum_, row_);
  if (steered) {
    row_[row_.size() - 4] = static_cast<double>(pathSegment_);
    row_[row_.size() - 3] = pathDirection(parameters_.loading.displacementPath, pathSegment_);
  }
  emission_.update(system_.breaks);
  row_[row_.size() - 2] = static_cast<double>(emission_.events().size());
  row_[row_.size() - 1] = emission_.bValue(system_.time, static_cast<std::size_t>(parameters_.emission.bWindow));
  series_.append(row_);
  if (watch_.notePeak(series_)) {
    peakSnapshot_ = snapshot("peak");
    postPeakSnapshot_ = {};
  }
  experiment_->afterRow(system_, series_);
  const double travel = series_.last(channel::kDisplacement);
  // While a loading path runs, an unloading is no failure: the post-peak state, the collapse and
  // the strain limit wait until the loading after the last target has passed the path's largest
  // target (the travel beyond anything the path reached: the test as without a path).
  const std::vector<double>& path = parameters_.loading.displacementPath;
  RowFacts facts;
  facts.pathDone = path.empty() || (pathSegment_ >= path.size() && travel > *std::max_element(path.begin(), path.end()));
  // Damaged: a load dip from a stress wave before any bond has broken is no peak and no collapse.
  facts.damaged = system_.bonds.size() == 0 || !system_.breaks.empty();
  facts.steps = system_.stepCount;
  const RowVerdict verdict = watch_.judgeRow(series_, facts, endLimits(), [&] { return experiment_->separated(system_); });
  if (verdict.pastPeak && !postPeakSnapshot_.valid() && verdict.load < kPostPeakFraction * verdict.peakLoad) {
    postPeakSnapshot_ = snapshot("post-peak");
  }
  endReason_ = verdict.end;
  return endReason_ == EndReason::Running;
}

}  // namespace polycrack
