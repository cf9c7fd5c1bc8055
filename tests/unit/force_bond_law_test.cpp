// The bond law's defaults stand in one place: a default BondLaw (what a System built by hand
// gets) is the config's default [bonds] section, and buildSystem copies the parameters over.
#include <gtest/gtest.h>

#include "polycrack/model/bonds.hpp"
#include "polycrack/model/parameters.hpp"
#include "polycrack/model/system.hpp"

namespace polycrack {
namespace {

TEST(BondLaw, DefaultsAreTheConfigDefaults) {
  const BondLaw law;
  const BondParameters parameters;
  EXPECT_EQ(law.model, parameters.model);
  EXPECT_EQ(law.maxStrain, parameters.maxStrain);
  EXPECT_EQ(law.maxRotation, parameters.maxRotation);
  EXPECT_EQ(law.damping, parameters.damping);
  const System system;
  EXPECT_EQ(system.bondLaw.model, parameters.model);
  EXPECT_EQ(system.bondLaw.maxRotation, parameters.maxRotation);
}

}  // namespace
}  // namespace polycrack
