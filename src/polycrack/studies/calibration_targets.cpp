#include "polycrack/studies/calibration_targets.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "polycrack/core/assert.hpp"

namespace polycrack {
namespace {

constexpr double kMPa = 1.0e6;

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return std::string(s.substr(first, last - first + 1));
}

std::string quantityList() {
  std::string list;
  for (const TargetQuantityInfo& q : targetQuantities()) list += std::string(list.empty() ? "" : ", ") + q.name;
  return list;
}

std::string classList() {
  std::string list;
  for (const std::string_view name : concreteClassNames()) list += std::string(list.empty() ? "" : " ") + std::string(name);
  return list;
}

// A value and its unit for messages: "38 MPa", "33.6 GPa", "140 N/m", "0.0022".
std::string formatValue(const TargetQuantityInfo& q, double value) {
  char text[64];
  if (std::string_view(q.unit) == "Pa") {
    if (std::abs(value) >= 1e9) {
      std::snprintf(text, sizeof text, "%.4g GPa", value / 1e9);
    } else {
      std::snprintf(text, sizeof text, "%.4g MPa", value / kMPa);
    }
  } else if (std::string_view(q.unit) == "-") {
    std::snprintf(text, sizeof text, "%.4g", value);
  } else {
    std::snprintf(text, sizeof text, "%.4g %s", value, q.unit);
  }
  return text;
}

const Target* find(const std::vector<Target>& targets, TargetQuantity quantity) {
  const auto it = std::find_if(targets.begin(), targets.end(), [quantity](const Target& t) { return t.quantity == quantity; });
  return it == targets.end() ? nullptr : &*it;
}

// f_ck [MPa] of every class and eps_c1 [per mille] of MC2010 Table 5.1-8.
struct ClassRow {
  std::string_view name;
  double characteristicStrengthMPa;
  double strainAtPeakPerMille;
};
constexpr std::array<ClassRow, 14> kClasses{{
    {"C12/15", 12, 1.8},  {"C16/20", 16, 1.9},  {"C20/25", 20, 2.0},   {"C25/30", 25, 2.1},   {"C30/37", 30, 2.2},
    {"C35/45", 35, 2.25}, {"C40/50", 40, 2.3},  {"C45/55", 45, 2.4},   {"C50/60", 50, 2.45},  {"C55/67", 55, 2.5},
    {"C60/75", 60, 2.6},  {"C70/85", 70, 2.7},  {"C80/95", 80, 2.8},   {"C90/105", 90, 2.8},
}};

}  // namespace

// Ranges: what concretes from lean to ultra-high strength span (MC2010 Tables 5.1-2 and 5.1-8
// span f_cm 20-98 MPa, f_ctm 1.6-5.0 MPa, E_ci 27-46 GPa, G_F 125-165 N/m, eps_c1 1.8-2.8 per
// mille), widened for lightweight and special concretes.
const std::vector<TargetQuantityInfo>& targetQuantities() {
  static const std::vector<TargetQuantityInfo> quantities{
      {TargetQuantity::CompressiveStrength, "f_c", "Pa", 5.0e6, 200.0e6},
      {TargetQuantity::TensileStrength, "f_t", "Pa", 0.3e6, 15.0e6},
      {TargetQuantity::SplittingStrength, "f_ct_sp", "Pa", 0.3e6, 15.0e6},
      {TargetQuantity::YoungsModulus, "E", "Pa", 5.0e9, 80.0e9},
      {TargetQuantity::FractureEnergy, "G_F", "N/m", 20.0, 500.0},
      {TargetQuantity::StrainRatio, "ratio", "-", 0.0, 0.5},
      {TargetQuantity::StrainAtPeak, "eps_c1", "-", 0.5e-3, 5.0e-3},
  };
  return quantities;
}

const TargetQuantityInfo& targetQuantityInfo(TargetQuantity quantity) {
  for (const TargetQuantityInfo& q : targetQuantities()) {
    if (q.quantity == quantity) return q;
  }
  POLYCRACK_ASSERT(false, "every quantity has its row");
  return targetQuantities().front();
}

std::vector<Target> parseTargets(std::string_view text) {
  std::vector<Target> targets;
  if (trim(text).empty()) throw TargetError("--target: an empty list (give name=value,..., names " + quantityList() + ")");
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    const std::string entry = trim(text.substr(begin, end - begin));
    begin = end + 1;
    const std::size_t eq = entry.find('=');
    if (eq == std::string::npos) throw TargetError("--target '" + entry + "': expected name=value (names " + quantityList() + ")");
    const std::string name = trim(std::string_view(entry).substr(0, eq));
    const std::string valueText = trim(std::string_view(entry).substr(eq + 1));
    const auto& all = targetQuantities();
    const auto info = std::find_if(all.begin(), all.end(), [&](const TargetQuantityInfo& q) { return name == q.name; });
    if (info == all.end()) throw TargetError("--target: unknown target '" + name + "' (the targets are " + quantityList() + ")");
    char* parsedEnd = nullptr;
    errno = 0;
    const double value = std::strtod(valueText.c_str(), &parsedEnd);
    if (valueText.empty() || parsedEnd != valueText.c_str() + valueText.size() || errno == ERANGE || !std::isfinite(value)) {
      throw TargetError("--target " + name + "=" + valueText + ": not a finite number (" + info->unit + ")");
    }
    if (value < info->lowest || value > info->highest) {
      const std::string unit = std::string_view(info->unit) == "-" ? "" : std::string(" ") + info->unit;
      throw TargetError("--target " + name + "=" + valueText + unit + ": out of the range of a concrete, " +
                        formatValue(*info, info->lowest) + " to " + formatValue(*info, info->highest));
    }
    if (find(targets, info->quantity) != nullptr) throw TargetError("--target: " + name + " is given twice");
    targets.push_back({info->quantity, value});
  }
  checkTargetSet(targets);
  return targets;
}

void checkTargetSet(const std::vector<Target>& targets) {
  const Target* compressive = find(targets, TargetQuantity::CompressiveStrength);
  const Target* tensile = find(targets, TargetQuantity::TensileStrength);
  const Target* splitting = find(targets, TargetQuantity::SplittingStrength);
  const Target* modulus = find(targets, TargetQuantity::YoungsModulus);
  const Target* strainAtPeak = find(targets, TargetQuantity::StrainAtPeak);
  if (tensile && splitting) {
    throw TargetError("--target: f_t and f_ct_sp together: both are the Brazilian's splitting strength (MC2010 "
                      "f_ct = alpha_sp f_ct,sp, alpha_sp = 1): give one");
  }
  if (const Target* t = tensile ? tensile : splitting; t && compressive) {
    const char* name = targetQuantityInfo(t->quantity).name;
    char line[300];
    if (t->value >= compressive->value) {
      std::snprintf(line, sizeof line, "--target: %s = %.4g MPa >= f_c = %.4g MPa: no concrete is as strong in tension as in compression",
                    name, t->value / kMPa, compressive->value / kMPa);
      throw TargetError(line);
    }
    const double ratio = t->value / compressive->value;
    if (ratio < 0.03 || ratio > 0.2) {
      std::snprintf(line, sizeof line, "--target: %s / f_c = %.3g: outside 0.03-0.2, the ratio of a concrete (MC2010: 0.05-0.08)",
                    name, ratio);
      throw TargetError(line);
    }
  }
  if (modulus && strainAtPeak && compressive) {
    const double k = modulus->value * strainAtPeak->value / compressive->value;
    if (k < 1.0 || k > 4.0) {
      char line[300];
      std::snprintf(line, sizeof line, "--target: E eps_c1 / f_c = %.3g: outside 1-4 (MC2010 Table 5.1-8: 1.3-2.5; below 1 the "
                    "peak lies above the initial tangent)", k);
      throw TargetError(line);
    }
  }
}

const std::vector<std::string_view>& concreteClassNames() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> v;
    for (const ClassRow& row : kClasses) v.push_back(row.name);
    return v;
  }();
  return names;
}

ConcreteClass concreteClass(std::string_view name) {
  const auto row = std::find_if(kClasses.begin(), kClasses.end(), [name](const ClassRow& r) { return r.name == name; });
  if (row == kClasses.end()) {
    throw TargetError("--class " + std::string(name.substr(0, 40)) + ": not a strength class of fib Model Code 2010 (the classes are " +
                      classList() + ")");
  }
  const double fck = row->characteristicStrengthMPa;
  const double fcm = fck + 8.0;                                                                         // eq. 5.1-1
  const double fctm = fck <= 50.0 ? 0.30 * std::pow(fck, 2.0 / 3.0) : 2.12 * std::log(1.0 + fcm / 10.0);  // eq. 5.1-3
  const double eci = 21.5e3 * std::cbrt(fcm / 10.0);                                                    // eq. 5.1-21 [MPa]
  const double gf = 73.0 * std::pow(fcm, 0.18);                                                         // eq. 5.1-9 [N/m]
  return {std::string(row->name), fck * kMPa, fcm * kMPa, fctm * kMPa, eci * kMPa, gf, 1e-3 * row->strainAtPeakPerMille};
}

std::vector<Target> concreteClassTargets(const ConcreteClass& c) {
  return {{TargetQuantity::CompressiveStrength, c.meanStrength},
          {TargetQuantity::TensileStrength, c.meanTensileStrength},
          {TargetQuantity::YoungsModulus, c.youngsModulus},
          {TargetQuantity::StrainAtPeak, c.strainAtPeak},
          {TargetQuantity::FractureEnergy, c.fractureEnergy}};
}

std::string describeTargets(const std::vector<Target>& targets) {
  std::string text;
  for (const Target& t : targets) {
    const TargetQuantityInfo& q = targetQuantityInfo(t.quantity);
    text += std::string(text.empty() ? "" : ", ") + q.name + " = " + formatValue(q, t.value);
  }
  return text;
}

}  // namespace polycrack
