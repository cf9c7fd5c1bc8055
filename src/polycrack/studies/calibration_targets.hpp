#pragma once
// What a calibration aims at: the macroscopic properties of a concrete, given one by one
// (`--target f_c=38e6,f_t=2.9e6,E=33e9`, SI units) or as the mean values of a strength class of
// fib Model Code 2010 (`--class C30/37`). Parsing and checking only: every refusal is a
// TargetError whose what() is one line naming the name or value (docs/calibration.md "Targets").
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace polycrack {

class TargetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The quantities a target may name, as `--target` spells them.
enum class TargetQuantity {
  CompressiveStrength,  // f_c [Pa]: peak stress of the compression test
  TensileStrength,      // f_t [Pa]: MC2010 f_ct = alpha_sp f_ct,sp with alpha_sp = 1 (eq. 5.1-4): the Brazilian
  SplittingStrength,    // f_ct_sp [Pa]: the Brazilian splitting strength
  YoungsModulus,        // E [Pa]: the compression test's chord modulus, 10-40 % of f_c
  FractureEnergy,       // G_F [N/m]: notched bending (not measured by an evaluation yet)
  StrainRatio,          // ratio [-]: -d eps_lat / d eps_long in the elastic window
  StrainAtPeak,         // eps_c1 [-]: compressive strain at the peak stress, positive
};

struct TargetQuantityInfo {
  TargetQuantity quantity;
  const char* name;      // as on the command line and in calibration.json
  const char* unit;      // SI
  double lowest;         // the documented physical range [lowest, highest] of a concrete
  double highest;
};
// Every quantity, in the order above.
const std::vector<TargetQuantityInfo>& targetQuantities();
const TargetQuantityInfo& targetQuantityInfo(TargetQuantity quantity);

struct Target {
  TargetQuantity quantity;
  double value;  // SI units
};

// Parses "name=value,name=value,...": throws TargetError on an empty list, an entry without '=',
// an unknown name (with the nearest one), a value that is no finite number, a value out of its
// range, a name given twice; then checks the set (checkTargetSet).
std::vector<Target> parseTargets(std::string_view text);

// Refuses a set of targets that no concrete has: f_t or f_ct_sp at or above f_c, or f_t / f_c
// outside [0.03, 0.2] (normal and high-strength concrete lie within 0.05-0.15: MC2010 Table
// 5.1-2 gives 0.051 for C90/105 and 0.080 for C12/15); f_t together with f_ct_sp (both are
// measured by the Brazilian, alpha_sp = 1); E eps_c1 / f_c below 1 (a curve above its initial
// tangent) or above 4 (MC2010 Table 5.1-8's plasticity number k lies within 1.3-2.5).
void checkTargetSet(const std::vector<Target>& targets);

// Mean values of a strength class of fib Model Code 2010 (section 5.1), SI units:
//   f_cm = f_ck + 8 MPa (eq. 5.1-1);
//   f_ctm = 0.30 f_ck^(2/3) up to C50/60, 2.12 ln(1 + f_cm / 10) above (eqs. 5.1-3a, 5.1-3b);
//   E_ci = E_c0 alpha_E (f_cm / 10)^(1/3), E_c0 = 21.5 GPa, alpha_E = 1 (quartzite, eq. 5.1-21);
//   G_F = 73 f_cm^0.18 N/m, f_cm in MPa (eq. 5.1-9);
//   eps_c1 from Table 5.1-8.
struct ConcreteClass {
  std::string name;              // "C30/37"
  double characteristicStrength; // f_ck [Pa]
  double meanStrength;           // f_cm [Pa]
  double meanTensileStrength;    // f_ctm [Pa]
  double youngsModulus;          // E_ci [Pa]
  double fractureEnergy;         // G_F [N/m]
  double strainAtPeak;           // eps_c1 [-]
};
// The classes C12/15 .. C90/105 of MC2010, in order.
const std::vector<std::string_view>& concreteClassNames();
// Throws TargetError for a name that is not one of concreteClassNames() (with the nearest).
ConcreteClass concreteClass(std::string_view name);
// The targets of a class: f_c, f_t, E, eps_c1 and G_F.
std::vector<Target> concreteClassTargets(const ConcreteClass& c);

// One line "f_c = 38 MPa, f_t = 2.9 MPa, ..." for messages and tables.
std::string describeTargets(const std::vector<Target>& targets);

}  // namespace polycrack
