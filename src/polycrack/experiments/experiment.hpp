#pragma once
// What a kind of laboratory test adds to the test rig (docs/architecture.md section 5): the
// bodies and their controls, the measurement channels and how they are read from the state, the
// test's load and its nominal strength. The run itself (steps, guards, peak, end criteria,
// snapshots, checkpoints) is the same for every test: experiments/lab_test.hpp.
#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "polycrack/analysis/rve_fields.hpp"
#include "polycrack/model/parameters.hpp"
#include "polycrack/model/series.hpp"
#include "polycrack/model/system.hpp"
#include "polycrack/specimen/specimen.hpp"

namespace polycrack {

// What every measurement may read besides the System: the RVE fields of the row's state and the
// central gauge region (analysis/rve_fields).
struct MeasurementContext {
  const RveFields& fields;
  const std::vector<std::uint32_t>& centralParticles;
};

class Experiment {
 public:
  virtual ~Experiment() = default;

  // The test's name in configs and summaries ("compression").
  virtual const char* kind() const = 0;

  // Adds the rig's bodies (with their controls and grips) to a System just built from the
  // specimen, before the time step and the first force evaluation.
  virtual void assemble(System& system, const Specimen& specimen) = 0;

  // The series' channels, in column order. Every test records channel::kTime, kDisplacement
  // (the moving body's travel), kLoad (the test's load, the peak's channel), kBrokenBars, kStep.
  virtual std::vector<Channel> channels() const = 0;

  // Quantities averaged over an output interval, like a load cell's reading (the platens'
  // loads): their number, and their values after each step.
  virtual std::size_t intervalQuantities() const = 0;
  virtual void sampleInterval(const System& system, std::span<double> values) const = 0;

  // The test's load at the current step [N] (what a bond break records).
  virtual double instantaneousLoad(const System& system) const = 0;

  // The row of the current state, in the order of channels(), from the interval means.
  virtual void measure(const System& system, const MeasurementContext& context, std::span<const double> intervalMeans,
                       std::span<double> row) const = 0;
};

// The experiment of parameters' test (today the compression test).
std::unique_ptr<Experiment> makeExperiment(const SimulationParameters& parameters);

}  // namespace polycrack
