// A mesostructured compression run through the program (docs/model.md section 10): breaks.csv's
// last column phase_pair is the phase pair of each broken bond, the VTK particle frames carry
// the phase field, 1 and 2 threads write the same files byte for byte; a homogeneous run has
// neither column nor field; an unplaceable area fraction ends with status 2 and one line that
// names mesostructure.area_fraction.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "polycrack/config/config.hpp"
#include "polycrack/formats/csv_writer.hpp"
#include "polycrack/sim/system_builder.hpp"
#include "polycrack/specimen/generator.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace polycrack {
namespace {
namespace fs = std::filesystem;
using testing::readTextFile;

// A 50 mm square of 2.5 mm cells, 35 % aggregate of 5-12 mm, a weak interface and a random
// strength so that bonds break within 2500 steps.
const char* kConfig = R"([specimen]
width = 0.05
height = 0.05
particle_size = 0.0025
[mesostructure]
area_fraction = 0.35
min_size = 0.005
max_size = 0.012
min_gap = 0.0005
aggregate_stiffness = 2.8
aggregate_strength = 0.714
interface_strength = 0.25
strength_spread = 0.3
[loading]
velocity = 0.2
[run]
max_steps = 2500
[output]
every = 100
vtk_every = 25
checkpoint_every = 0
)";

void write(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

TEST(MesostructureRun, BreaksCarryThePhasePairAndFramesThePhase) {
  testing::TempDir work("mesostructure", "run");
  write(work.path() / "concrete.toml", kConfig);
  for (const char* threads : {"1", "2"}) {
    const testing::ProcessResult r = testing::runPolycrack(
        {"run", "concrete.toml", "--out", std::string("t") + threads, "--threads", threads, "--quiet"}, work.path());
    ASSERT_EQ(r.status, 0) << r.err;
  }
  const CsvTable breaks = readCsvTable(work.path() / "t1" / "breaks.csv");
  ASSERT_EQ(breaks.columns().back(), "phase_pair");
  ASSERT_GT(breaks.rowCount(), 0u) << "no bond broke: the test checks nothing";
  // The phase pairs of the bonds as the System builder gives them.
  const SimulationParameters p = loadConfig(work.path() / "concrete.toml", {});
  const Specimen specimen = generateSpecimen(p.specimen);
  const System s = buildSystem(specimen, p);
  const std::size_t bondColumn = breaks.columnIndex("bond"), pairColumn = breaks.columnIndex("phase_pair");
  int interface = 0;
  for (std::size_t r = 0; r < breaks.rowCount(); ++r) {
    const std::size_t bond = static_cast<std::size_t>(breaks.value(r, bondColumn));
    ASSERT_LT(bond, s.bonds.size());
    EXPECT_EQ(breaks.value(r, pairColumn), static_cast<double>(s.bonds.phasePair[bond])) << "row " << r;
    interface += s.bonds.phasePair[bond] == static_cast<std::uint8_t>(PhasePair::Interface);
  }
  EXPECT_GT(interface, 0) << "the weak interface breaks first";
  EXPECT_NE(readTextFile(work.path() / "t1" / "vtk" / "particles_final.vtp").find("Name=\"phase\""), std::string::npos);
  for (const char* file : {"series.csv", "breaks.csv", "vtk/particles_final.vtp"}) {
    EXPECT_EQ(readTextFile(work.path() / "t1" / file), readTextFile(work.path() / "t2" / file)) << file;
  }
}

TEST(MesostructureRun, HomogeneousRunHasNoPhaseColumn) {
  testing::TempDir work("mesostructure", "homogeneous");
  write(work.path() / "plain.toml", kConfig);
  const testing::ProcessResult r = testing::runPolycrack(
      {"run", "plain.toml", "--out", "t", "--threads", "1", "--quiet", "--set", "mesostructure.area_fraction=0",
       "--set", "run.max_steps=300"},
      work.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string header = readTextFile(work.path() / "t" / "breaks.csv").substr(0, 80);
  EXPECT_EQ(header.rfind("time_s,x_m,y_m,angle_rad,load_N,step,bond,strain\n", 0), 0u) << header;
  EXPECT_EQ(readTextFile(work.path() / "t" / "vtk" / "particles_final.vtp").find("Name=\"phase\""), std::string::npos);
}

TEST(MesostructureRun, UnplaceableFractionEndsWithStatusTwo) {
  testing::TempDir work("mesostructure", "dense");
  write(work.path() / "dense.toml", kConfig);
  const testing::ProcessResult r = testing::runPolycrack(
      {"run", "dense.toml", "--out", "t", "--quiet", "--set", "mesostructure.area_fraction=0.68"}, work.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("mesostructure.area_fraction: 0.68 cannot be placed"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  EXPECT_FALSE(fs::exists(work.path() / "t" / "series.csv"));
}

}  // namespace
}  // namespace polycrack
