// libFuzzer target: the config reader on arbitrary bytes, and the test of every config it accepts.
// parseConfig may reject the input with ConfigError (one line, non-empty); an accepted config of a
// small specimen (at most kMaxFuzzCells lattice cells, so that an input takes milliseconds) is then
// generated and its test built as `run` builds it, where the specimen may still be refused with
// SpecimenError (one line), and advanced by one time step; a 3D config (no engine yet) has its
// specimen generated, whose cells must fill the outline. Anything else (a crash, a sanitizer
// report, another exception, an accepted config that fails its own invariants) is a finding.
// Input: TOML text, then optionally 0xFF-separated --set arguments.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/config/config.hpp"
#include "polycrack/specimen/generator.hpp"
#include "polycrack/specimen3d/specimen.hpp"

namespace {

// [lattice cells] the largest specimen whose test the fuzzer builds and steps.
constexpr double kMaxFuzzCells = 600.0;

// One message line, as every refusal of user input is.
void expectOneLine(const std::exception& e) {
  const std::string_view message = e.what();
  if (message.empty() || message.find('\n') != std::string_view::npos) std::abort();
}

// Builds the test of an accepted config and takes one step: a refusal is a SpecimenError.
void buildAndStep(polycrack::SimulationParameters p) {
  const double cells = std::ceil(p.specimen.width / p.specimen.particleSize) *
                       std::ceil(p.specimen.height / p.specimen.particleSize);
  if (!(cells <= kMaxFuzzCells)) return;
  p.output.every = 1;
  try {
    const polycrack::Specimen specimen = polycrack::generateSpecimen(p.specimen);
    polycrack::LabTest test(p, specimen);
    test.advance();
  } catch (const polycrack::SpecimenError& e) {
    expectOneLine(e);
  }
}

// Generates the 3D specimen of an accepted config: its cells' volumes sum to the outline's; with a
// bending prism's notch (specimen3d/notch3d: the cells whose centroid lies in the slot removed),
// to at most the outline's and at least the outline's less the slot widened by two cells on each
// side and deepened by two, (w + 4 a) (a0 + 2 a) b, which holds every removed cell.
void generate3D(const polycrack::SimulationParameters& p) {
  const polycrack::SpecimenParameters& s = p.specimen;
  const bool cylinder = s.shape == polycrack::SpecimenShape::Cylinder;
  const double x = cylinder ? s.diameter : s.width, z = cylinder ? s.diameter : s.depth;
  if (!(s.particleSize > 0 && s.particleSize <= std::min({x, s.height, z}))) std::abort();
  const double cells = std::ceil(x / s.particleSize) * std::ceil(s.height / s.particleSize) * std::ceil(z / s.particleSize);
  if (!(cells <= kMaxFuzzCells)) return;
  try {
    const polycrack::Specimen3D specimen = polycrack::generateSpecimen3D(s);
    double volume = 0.0;
    for (double v : specimen.volume) volume += v;
    const double outline = specimen.outline.volume();
    const bool notched = s.notchDepth > 0.0 && !cylinder;
    if (!notched && !(std::abs(volume / outline - 1.0) < 1e-9)) std::abort();
    const double a = s.particleSize;
    const double slot = (s.notchWidth + 4.0 * a) * (s.notchDepth + 2.0 * a) * z;
    if (notched && !(volume <= outline * (1.0 + 1e-9) && volume >= outline - slot)) std::abort();
  } catch (const polycrack::SpecimenError& e) {
    expectOneLine(e);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t split = input.find('\xff');
  const std::string_view text = input.substr(0, split);
  std::vector<std::string> overrides;
  if (split != std::string_view::npos) {
    std::string_view rest = input.substr(split + 1);
    while (true) {
      const std::size_t next = rest.find('\xff');
      overrides.emplace_back(rest.substr(0, next));
      if (next == std::string_view::npos) break;
      rest = rest.substr(next + 1);
    }
  }
  try {
    const polycrack::SimulationParameters p = polycrack::parseConfig(text, "fuzz.toml", overrides);
    // Accepted: the TOML written back is read back the same, and the validated ranges hold.
    const polycrack::SimulationParameters again = polycrack::parseConfig(polycrack::parametersToToml(p), "again", {});
    if (polycrack::parametersToJson(again) != polycrack::parametersToJson(p)) std::abort();
    if (p.specimen.dimensions == 3) {
      generate3D(p);
      return 0;
    }
    const bool sane = p.specimen.width > 0 && p.specimen.height > 0 && p.specimen.particleSize > 0 &&
                      p.specimen.particleSize <= std::min(p.specimen.width, p.specimen.height) &&
                      std::isfinite(p.material.contactStiffness) && p.output.every >= 1 && p.run.maxSteps >= 1;
    if (!sane) std::abort();
    buildAndStep(p);
  } catch (const polycrack::ConfigError& e) {
    expectOneLine(e);
  }
  return 0;
}
