// Generates the specimen of examples/quick.toml (10 cm square, 5 mm particles, seed 1) with the
// installed library and prints its particle count as `polycrack generate` does.
#include <cstdio>

#include "polycrack/specimen/generator.hpp"

int main() {
  polycrack::SpecimenParameters parameters;
  parameters.width = 0.1;
  parameters.height = 0.1;
  parameters.particleSize = 0.005;
  parameters.seed = 1;
  const polycrack::Specimen specimen = polycrack::generateSpecimen(parameters);
  std::printf("specimen: %zu particles\n", specimen.particles.size());
  return 0;
}
