#pragma once
// Colour maps for particle pictures: a perceptually uniform sequential map (matplotlib's viridis)
// for fields of one sign (damage, |sigma|) and a diverging map (Moreland's cool-warm) for signed
// fields (stress, strain), centred on zero by the caller.
#include <cstdint>

namespace polycrack {

struct Rgb {
  double r = 0.0;  // [0, 1]
  double g = 0.0;
  double b = 0.0;
};

enum class Colormap { Sequential, Diverging };

// The colour at t in [0, 1] (clamped; NaN gives kNoValueColour), linear between 17 samples of
// the matplotlib map.
Rgb colormapColour(Colormap map, double t);

// Particles without a value (NaN), e.g. no complete RVE at the boundary.
inline constexpr Rgb kNoValueColour{0.85, 0.85, 0.85};

}  // namespace polycrack
