#pragma once
// The registry of the bond kinds (force/bond_kind.hpp): which kind a BondLaw selects, and the one
// switch that turns it into a type, outside every loop (static dispatch: the step's loops are
// instantiated per kind; no virtual call, no function pointer in them). A new kind is one unit
// (its struct) plus one enumerator, one case in bondKindOf and one in withBondKind.
#include <utility>

#include "polycrack/force/bar_bond.hpp"
#include "polycrack/force/frame_bond.hpp"
#include "polycrack/force/surface_bond.hpp"
#include "polycrack/model/bonds.hpp"

namespace polycrack {

enum class BondKind { Bar, EulerBernoulliBeam, TimoshenkoBeam, SurfaceBeam };

// The kind of the law's bonds (a law without bonds, BondModel::None, selects the bar: it has none
// to evaluate); beams with the failure surface are one kind for either beam theory (their Phi
// column is 0 for Euler-Bernoulli).
inline BondKind bondKindOf(const BondLaw& law) {
  if (law.model != BondModel::Beam) return BondKind::Bar;
  if (law.failure == BondFailure::Surface) return BondKind::SurfaceBeam;
  return law.beamTheory == BeamTheory::EulerBernoulli ? BondKind::EulerBernoulliBeam : BondKind::TimoshenkoBeam;
}

// f(K{}) for the kind K that `kind` names; its result.
template <class F>
decltype(auto) withBondKind(BondKind kind, F&& f) {
  switch (kind) {
    case BondKind::EulerBernoulliBeam: return std::forward<F>(f)(EulerBernoulliBond{});
    case BondKind::TimoshenkoBeam: return std::forward<F>(f)(TimoshenkoBond{});
    case BondKind::SurfaceBeam: return std::forward<F>(f)(SurfaceBond{});
    case BondKind::Bar: break;
  }
  return std::forward<F>(f)(BarBond{});
}

}  // namespace polycrack
