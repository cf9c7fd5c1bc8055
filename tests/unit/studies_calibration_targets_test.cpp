// The targets of a calibration: the fib Model Code 2010 mean values of every strength class
// against the tables of MC2010 (Table 5.1-2: f_cm, f_ctm; Table 5.1-8: E_ci, eps_c1), the parsing of
// `--target` and every refusal with its message.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "polycrack/studies/calibration_targets.hpp"

namespace polycrack {
namespace {

// MC2010 Tables 5.1-2 (f_cm, f_ctm, MPa) and 5.1-8 (E_ci GPa, eps_c1 per mille), as printed:
// f_ctm to 0.1 MPa, E_ci to 0.1 GPa.
struct TableRow {
  const char* name;
  double fcm, fctm, eci, epsc1;
};
constexpr TableRow kTable[] = {
    {"C12/15", 20, 1.6, 27.1, 1.8},  {"C16/20", 24, 1.9, 28.8, 1.9},  {"C20/25", 28, 2.2, 30.3, 2.0},
    {"C25/30", 33, 2.6, 32.0, 2.1},  {"C30/37", 38, 2.9, 33.6, 2.2},  {"C35/45", 43, 3.2, 35.0, 2.25},
    {"C40/50", 48, 3.5, 36.3, 2.3},  {"C45/55", 53, 3.8, 37.5, 2.4},  {"C50/60", 58, 4.1, 38.6, 2.45},
    {"C55/67", 63, 4.2, 39.7, 2.5},  {"C60/75", 68, 4.4, 40.7, 2.6},  {"C70/85", 78, 4.6, 42.6, 2.7},
    {"C80/95", 88, 4.8, 44.4, 2.8},  {"C90/105", 98, 5.0, 46.0, 2.8},
};

TEST(ConcreteClass, EveryClassMatchesTheModelCodeTables) {
  ASSERT_EQ(concreteClassNames().size(), std::size(kTable));
  for (const TableRow& row : kTable) {
    const ConcreteClass c = concreteClass(row.name);
    EXPECT_DOUBLE_EQ(c.meanStrength, row.fcm * 1e6) << row.name;
    // Half the last printed digit: the tables are rounded.
    EXPECT_NEAR(c.meanTensileStrength / 1e6, row.fctm, 0.05 + 1e-9) << row.name;
    EXPECT_NEAR(c.youngsModulus / 1e9, row.eci, 0.05 + 1e-9) << row.name;
    EXPECT_DOUBLE_EQ(c.strainAtPeak, row.epsc1 * 1e-3) << row.name;
    EXPECT_LT(c.meanTensileStrength / c.meanStrength, 0.09) << row.name;
  }
}

TEST(ConcreteClass, C30_37WithinHalfAPercent) {
  const ConcreteClass c = concreteClass("C30/37");
  EXPECT_NEAR(c.meanStrength, 38e6, 0.005 * 38e6);
  EXPECT_NEAR(c.meanTensileStrength, 2.90e6, 0.005 * 2.90e6);   // 0.3 * 30^(2/3) = 2.8965
  EXPECT_NEAR(c.youngsModulus, 33.6e9, 0.005 * 33.6e9);        // 21.5 * 3.8^(1/3) = 33.55
  EXPECT_NEAR(c.fractureEnergy, 140.5, 0.005 * 140.5);         // 73 * 38^0.18 = 140.50
  EXPECT_EQ(c.name, "C30/37");
}

TEST(ConcreteClass, HighStrengthUsesTheLogarithmicTensileLaw) {
  // Above C50/60: f_ctm = 2.12 ln(1 + f_cm / 10); C55/67: 2.12 ln 7.3 = 4.214 MPa, where
  // 0.3 f_ck^(2/3) would give 4.34.
  EXPECT_NEAR(concreteClass("C55/67").meanTensileStrength, 4.214e6, 0.002e6);
  EXPECT_NEAR(concreteClass("C50/60").meanTensileStrength, 4.072e6, 0.002e6);  // 0.3 * 50^(2/3)
}

TEST(ConcreteClass, ClassTargetsAreTheMeanValues) {
  const ConcreteClass c = concreteClass("C20/25");
  const std::vector<Target> t = concreteClassTargets(c);
  ASSERT_EQ(t.size(), 5u);
  EXPECT_EQ(t[0].quantity, TargetQuantity::CompressiveStrength);
  EXPECT_DOUBLE_EQ(t[0].value, 28e6);
  EXPECT_NO_THROW(checkTargetSet(t));
}

std::string refusal(const std::string& text) {
  try {
    parseTargets(text);
  } catch (const TargetError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(Targets, ParsesNamesAndSiValues) {
  const std::vector<Target> t = parseTargets("f_c=38e6, f_t=2.9e6,E=33e9,ratio=0.2,eps_c1=0.0022");
  ASSERT_EQ(t.size(), 5u);
  EXPECT_EQ(t[0].quantity, TargetQuantity::CompressiveStrength);
  EXPECT_DOUBLE_EQ(t[0].value, 38e6);
  EXPECT_EQ(t[1].quantity, TargetQuantity::TensileStrength);
  EXPECT_EQ(t[2].quantity, TargetQuantity::YoungsModulus);
  EXPECT_DOUBLE_EQ(t[3].value, 0.2);
  EXPECT_EQ(t[4].quantity, TargetQuantity::StrainAtPeak);
  EXPECT_EQ(parseTargets("f_ct_sp=3.2e6")[0].quantity, TargetQuantity::SplittingStrength);
  EXPECT_EQ(parseTargets("G_F=140")[0].quantity, TargetQuantity::FractureEnergy);
}

TEST(Targets, EveryRefusalNamesWhatIsWrong) {
  const struct {
    const char* text;
    const char* message;
  } cases[] = {
      {"", "--target: an empty list"},
      {"f_c", "--target 'f_c': expected name=value"},
      {"fc=38e6", "unknown target 'fc' (the targets are f_c, f_t, f_ct_sp, E, G_F, ratio, eps_c1)"},
      {"f_c=abc", "--target f_c=abc: not a finite number (Pa)"},
      {"f_c=38e6x", "f_c=38e6x: not a finite number"},
      {"f_c=", "f_c=: not a finite number"},
      {"f_c=inf", "f_c=inf: not a finite number"},
      {"f_c=nan", "f_c=nan: not a finite number"},
      {"f_c=1e400", "not a finite number"},
      {"f_c=38", "--target f_c=38 Pa: out of the range of a concrete, 5 MPa to 200 MPa"},
      {"f_c=-38e6", "out of the range of a concrete"},
      {"E=33", "--target E=33 Pa: out of the range of a concrete, 5 GPa to 80 GPa"},
      {"G_F=1e5", "G_F=1e5 N/m: out of the range of a concrete, 20 N/m to 500 N/m"},
      {"ratio=0.6", "ratio=0.6: out of the range of a concrete, 0 to 0.5"},
      {"eps_c1=0.02", "eps_c1=0.02: out of the range"},
      {"f_c=38e6,f_c=40e6", "f_c is given twice"},
      {"f_c=10e6,f_t=12e6", "f_t = 12 MPa >= f_c = 10 MPa: no concrete is as strong in tension as in compression"},
      {"f_c=100e6,f_t=2e6", "f_t / f_c = 0.02: outside 0.03-0.2"},
      {"f_c=20e6,f_ct_sp=5e6", "f_ct_sp / f_c = 0.25: outside 0.03-0.2"},
      {"f_t=3e6,f_ct_sp=3e6", "f_t and f_ct_sp together"},
      {"f_c=38e6,E=10e9,eps_c1=0.001", "E eps_c1 / f_c = 0.263: outside 1-4"},
      {"f_c=,", "not a finite number"},
  };
  for (const auto& c : cases) {
    const std::string message = refusal(c.text);
    EXPECT_NE(message.find(c.message), std::string::npos) << "'" << c.text << "': " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(ConcreteClass, UnknownClassIsRefusedWithTheList) {
  for (const char* name : {"C33/40", "c30/37", "C30", "", "C100/115"}) {
    try {
      concreteClass(name);
      ADD_FAILURE() << name << " accepted";
    } catch (const TargetError& e) {
      EXPECT_NE(std::string(e.what()).find("not a strength class of fib Model Code 2010 (the classes are C12/15"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(Targets, DescribeGivesUnits) {
  EXPECT_EQ(describeTargets(parseTargets("f_c=38e6,E=33.6e9,G_F=140,ratio=0.2")),
            "f_c = 38 MPa, E = 33.6 GPa, G_F = 140 N/m, ratio = 0.2");
}

}  // namespace
}  // namespace polycrack
