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

// The beams' failure: the paper's rule, or the failure surface with the strengths of
// examples/surface.toml (f_t 20 MPa, s 54 MPa, mu 0.2, sigma_c 300 MPa, G_F 100 N/m).
inline LabTest preloadedCube(double particleSize, BondModel model = BondModel::Bar,
                             BondFailure failure = BondFailure::Paper) {
  SimulationParameters p;
  p.specimen.particleSize = particleSize;
  p.material.normalDamping = 1.0e5;
  p.material.tangentialDamping = 1.0e5;
  p.bonds.model = model;
  p.bonds.failure = failure;
  if (failure == BondFailure::Surface) {
    p.bonds.surface.tensileStrength = 2.0e7;
    p.bonds.surface.shearStrength = 5.4e7;
    p.bonds.surface.compressiveStrength = 3.0e8;
    p.bonds.surface.fractureEnergy = 100.0;
  }
  p.bonds.damping = 1.0e5;
  p.output.every = 100;
  LabTest test(p, generateSpecimen(p.specimen));
  preload(test);
  return test;
}

}  // namespace polycrack::bench
