// The calibrated concrete (examples/concrete.toml; docs/model.md, "Calibration of the concrete")
// in the rig's direct tension test, in-process: examples/tension.toml's prism (5 cm x 10 cm, 10 cm
// thick, glued grips, 0.1 m/s) with the concrete's [mesostructure], [material] and [bonds] and its
// 2 mm particles, as `scripts/validate --suite mesostructure` runs it. Asserts what the
// calibration set and the mesostructure explains:
// - the prism separates, at a tensile strength in the band of normal concrete for the concrete's
//   f_c of 34 MPa: fib Model Code 2010 f_ctm = 0.3 (f_cm - 8 MPa)^(2/3) = 2.9 MPa, band 2.0-3.5
//   MPa (measured 2.63 MPa; the homogeneous default material gives 25 MPa, docs/validation.md);
// - the interface is the weakest link: the share of interface bonds among the bonds broken by
//   the peak is at least twice their share among all bonds (Hsu et al. 1963: bond cracks first).
// About 15 s (RelWithDebInfo, one thread); label `slow`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "polycrack/experiments/lab_test.hpp"
#include "polycrack/config/config.hpp"
#include "polycrack/specimen/generator.hpp"
#include "polycrack/specimen/specimen.hpp"
#include "support/process.hpp"

namespace polycrack {
namespace {

// The sections `names` of a TOML text (each from its header to the next header), concatenated.
std::string sectionsOf(const std::string& text, const std::vector<std::string>& names) {
  std::string out;
  bool keep = false;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::string line = text.substr(at, end - at);
    if (!line.empty() && line[0] == '[') {
      keep = false;
      for (const std::string& n : names) keep = keep || line.rfind("[" + n + "]", 0) == 0;
    }
    if (keep) out += line + "\n";
    at = end + 1;
  }
  return out;
}

TEST(ConcreteValidation, TensionStrengthOfNormalConcreteAndTheInterfaceFirst) {
  const std::string examples = std::string(POLYCRACK_SOURCE_DIR) + "/examples/";
  const std::string concrete = testing::readTextFile(examples + "concrete.toml");
  const std::string text = testing::readTextFile(examples + "tension.toml") +
                           sectionsOf(concrete, {"mesostructure", "material", "bonds"});
  ASSERT_NE(text.find("[mesostructure]"), std::string::npos);
  SimulationParameters p = parseConfig(text, "tension+concrete.toml",
                                       {"specimen.particle_size=0.002", "run.threads=1", "output.vtk_every=0"});
  ASSERT_GT(p.specimen.mesostructure.areaFraction, 0.0);
  LabTest test(p, generateSpecimen(p.specimen));
  while (test.advance()) {
  }
  ASSERT_EQ(test.endReason(), EndReason::Collapse) << "the prism separates";
  const double strength = test.atPeak(channel::kStress);
  const System& s = test.system();
  const std::vector<std::uint8_t>& brokenAtPeak = test.peakSnapshot().broken;
  ASSERT_EQ(brokenAtPeak.size(), s.bonds.size());
  std::size_t interfaceBonds = 0, broken = 0, interfaceBroken = 0;
  for (std::size_t b = 0; b < s.bonds.size(); ++b) {
    const bool interface = s.bonds.phasePair[b] == static_cast<std::uint8_t>(PhasePair::Interface);
    interfaceBonds += interface ? 1 : 0;
    broken += brokenAtPeak[b];
    interfaceBroken += interface && brokenAtPeak[b] ? 1 : 0;
  }
  const double interfaceShare = static_cast<double>(interfaceBonds) / static_cast<double>(s.bonds.size());
  const double brokenInterfaceShare = broken > 0 ? static_cast<double>(interfaceBroken) / static_cast<double>(broken) : 0.0;
  std::printf("f_t %.3f MPa; %zu bonds broken by the peak, %.2f of them interface bonds (%.2f of all bonds)\n",
              strength * 1e-6, broken, brokenInterfaceShare, interfaceShare);
  EXPECT_GE(strength, 2.0e6);
  EXPECT_LE(strength, 3.5e6);
  ASSERT_GT(broken, 0u);
  EXPECT_GE(brokenInterfaceShare, 2.0 * interfaceShare);
}

}  // namespace
}  // namespace polycrack
