#pragma once
// The paper's cube (10 cm, d = 0.1 m, particle size a), preloaded by running the compression test
// to about 0.4 per mille of platen strain (elastic, no breaks yet) so that every neighbour pair is
// in contact as in a real run. Shared by the benchmarks that need a real specimen's arrays.
#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/specimen/generator.hpp"

namespace polycrack::bench {

// Runs `test` until the platen has travelled 0.4 per mille of the specimen height (its series
// rows, output.every steps apart, record the travel).
inline void preload(LabTest& test) {
  const double target = 0.4e-3 * test.parameters().specimen.height;
  while (test.series().empty() || test.series().last(channel::kDisplacement) < target) test.advance();
}

inline LabTest preloadedCube(double particleSize, BondModel model = BondModel::Bar) {
  SimulationParameters p;
  p.specimen.particleSize = particleSize;
  p.material.normalDamping = 1.0e5;
  p.material.tangentialDamping = 1.0e5;
  p.bonds.model = model;
  p.bonds.damping = 1.0e5;
  p.output.every = 100;
  LabTest test(p, generateSpecimen(p.specimen));
  preload(test);
  return test;
}

}  // namespace polycrack::bench
