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

// A figure of the whole run that a test adds to summary.json (the bending test's fracture
// energy), with its unit in the name.
struct SummaryFigure {
  std::string name;
  double value = 0.0;
};

// The body a test moves at loading.velocity (the upper platen, strip or grip, the loading nose):
// its index and the unit direction of its travel (the series' displacement_m is the body's
// displacement along it).
struct MovingBody {
  std::size_t body = 0;
  Vec2 direction{0.0, -1.0};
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

  // Called after each series row, before the end criteria: an experiment may change its bodies'
  // controls between rows (the biaxial test starts its axial platen once the confinement is
  // reached). It gets the System's state alone (model/system.hpp SystemState: what a checkpoint
  // saves, a body's prescribed velocity and servo state included), never its constants or the
  // step's workspace.
  virtual void afterRow(SystemState&, const Series&) {}

  // Whether the specimen has come apart (the tension test: no intact bond joins the grips); the
  // run then ends (EndReason::Separated). Checked once per series row.
  virtual bool separated(const System&) const { return false; }

  // The moving body, which loading.displacement_path steers (experiments/loading_path.hpp).
  virtual MovingBody movingBody() const = 0;

  // The strain limit of the test where run.max_strain is 0 (LabTest::maxStrain); 0 = none.
  virtual double defaultMaxStrain() const { return 0.0; }

  // Figures of the whole run for summary.json, computed from the series at the end (the
  // keys that read one channel at the peak are the summary's own: reports/run_directory).
  virtual std::vector<SummaryFigure> summaryFigures(const Series&) const { return {}; }
};

// The loading pair of the compression, Brazilian and tension tests: body 0 fixed below the
// specimen (axis up), body 1 above it moving at `upperVelocity` (axis down), no friction (the
// experiment sets it).
std::vector<Body> loadingPair(const char* lowerName, const ConvexPolygon& lowerPolygon, const char* upperName,
                              const ConvexPolygon& upperPolygon, Vec2 upperVelocity);

// The two bodies of a test that loads the specimen between a fixed body below and a moving body
// above along y (platens, strips, grips): the mean of their axial forces, `sign` = +1 for
// compression positive (pressing bodies), -1 for tension positive (grips), and their interval
// quantities in the order (upper, lower).
struct AxialPair {
  std::size_t lower = 0, upper = 1;  // body indices
  double sign = 1.0;
  void sample(const System& s, std::span<double> values) const {
    values[0] = sign * s.bodies[upper].axialForce();
    values[1] = sign * s.bodies[lower].axialForce();
  }
  double load(const System& s) const {
    return 0.5 * (sign * s.bodies[upper].axialForce() + sign * s.bodies[lower].axialForce());
  }
};

// The experiment of parameters.test.kind (compression, brazilian, bending, tension, biaxial).
std::unique_ptr<Experiment> makeExperiment(const SimulationParameters& parameters);

}  // namespace polycrack
