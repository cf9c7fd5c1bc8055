#include "polycrack/experiments/experiment.hpp"

#include <stdexcept>

#include "polycrack/experiments/bending.hpp"
#include "polycrack/experiments/biaxial.hpp"
#include "polycrack/experiments/brazilian.hpp"
#include "polycrack/experiments/compression.hpp"
#include "polycrack/experiments/tension.hpp"

namespace polycrack {

std::vector<Body> loadingPair(const char* lowerName, const ConvexPolygon& lowerPolygon, const char* upperName,
                              const ConvexPolygon& upperPolygon, Vec2 upperVelocity) {
  Body lower, upper;
  lower.name = lowerName;
  lower.polygon = lowerPolygon;
  lower.axis = {0.0, 1.0};
  lower.control.kind = BodyControlKind::Fixed;
  upper.name = upperName;
  upper.polygon = upperPolygon;
  upper.axis = {0.0, -1.0};
  upper.control.kind = BodyControlKind::Velocity;
  upper.control.velocity = upperVelocity;
  return {lower, upper};
}

std::unique_ptr<Experiment> makeExperiment(const SimulationParameters& parameters) {
  switch (parameters.test.kind) {
    case TestKind::Compression: return std::make_unique<CompressionExperiment>(parameters);
    case TestKind::Brazilian: return std::make_unique<BrazilianExperiment>(parameters);
    case TestKind::Tension: return std::make_unique<TensionExperiment>(parameters);
    case TestKind::Biaxial: return std::make_unique<BiaxialExperiment>(parameters);
    case TestKind::Bending: return std::make_unique<BendingExperiment>(parameters);
    case TestKind::Triaxial: throw std::invalid_argument("test.kind = \"triaxial\" is a test of the 3D rig (specimen.dimensions = 3)");
  }
  return std::make_unique<CompressionExperiment>(parameters);
}

}  // namespace polycrack
