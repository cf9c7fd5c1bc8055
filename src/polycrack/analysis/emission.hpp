#pragma once
// Acoustic emission from the breaks (docs/emission.md): the breaks clustered into events, each
// event's location, released energy, moment tensor, magnitude and source type, and Aki's b-value
// of the events' magnitudes. Read-only post-processing of System::breaks; the catalogue is a
// function of the breaks alone (fed in the order they happened, in one pass or row by row).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "polycrack/core/vec2.hpp"
#include "polycrack/model/bonds.hpp"
#include "polycrack/model/parameters.hpp"

namespace polycrack {

// The clustering window of Hazzard and Young (2000): breaks within `distance` of each other and
// within `time`, the time a crack at crack_speed_fraction of the shear wave speed needs to cross
// that distance, belong to one event.
struct EmissionWindow {
  double distance = 0.0;  // r_c [m] (0, inf)
  double time = 0.0;      // T_c = r_c / (f v_s) [s] (0, inf)
};
// v_s [m/s] of the parameters: emission.shear_wave_speed, or sqrt(E_b / (2 (1 + 0.2) rho)).
double emissionShearWaveSpeed(const SimulationParameters& parameters);
EmissionWindow emissionWindow(const SimulationParameters& parameters);

// A plane moment tensor, symmetric [N m].
struct MomentTensor2 {
  double xx = 0.0, yy = 0.0, xy = 0.0;
};
// The force dipoles a break releases (Hazzard and Young 2002, reduced to the broken bond): the
// bond held F on the first particle (at x_i) and -F on the second (at x_j = x_i + d), a force
// system of moment sum_p x_p (x) F_p = -d (x) F; the break removes it, which acts on the particles
// as its opposite, of moment +F (x) d. Symmetrised: M = (F d^T + d F^T) / 2. A bar in tension
// (F = N e on the first particle, towards the second, N > 0, d = L e) gives M = N L e e^T, an
// opening dipole.
MomentTensor2 breakMomentTensor(Vec2 forceOnFirst, Vec2 chord);
// M_0 = sqrt(sum_ij m_ij^2 / 2) [N m] (Silver and Jordan 1982): |m| for a double couple (+m, -m).
double scalarMoment(const MomentTensor2& m);
// M_w = 2/3 log10 M_0 - 6 (M_0 in N m; Hanks and Kanamori 1979 without the 0.07); NaN for M_0 = 0.
double momentMagnitude(double scalarMoment);
// The principal values m_1 >= m_2 of M.
void principalMoments(const MomentTensor2& m, double* largest, double* smallest);

// The source type from the principal values (docs/emission.md): the signed isotropic fraction
// R = m_iso / (|m_iso| + m_dev), m_iso = (m_1 + m_2) / 2, m_dev = (m_1 - m_2) / 2, and the shear
// ratio X = 1 - 2 R (the plane analogue of Ohtsu's SiGMA ratio: 0 for an opening dipole, 1 for pure
// shear, above 1 for a closing source). Tensile X < 0.4, shear X > 0.6, mixed between (Ohtsu's
// limits of 40 and 60 %). X = 1 for M = 0.
enum class SourceType : std::uint8_t { Tensile = 0, Mixed = 1, Shear = 2 };
inline constexpr double kTensileShearRatio = 0.4;
inline constexpr double kShearShearRatio = 0.6;
double shearRatio(const MomentTensor2& m);
SourceType sourceType(const MomentTensor2& m);
const char* sourceTypeName(SourceType type);

// One event: the sums over its breaks.
struct EmissionEvent {
  double time = 0.0;          // its first break's [s]
  double lastTime = 0.0;      // its last break's [s]
  double load = 0.0;          // the test's load at its first break [N]
  std::uint32_t breaks = 0;
  double energy = 0.0;        // sum of the breaks' stored elastic energy [J]
  Vec2 energyMoment{};        // sum of E_b x_b [J m]
  Vec2 positionSum{};         // sum of x_b [m]
  MomentTensor2 moment;       // sum of the breaks' tensors [N m]
  // The energy-weighted location sum E_b x_b / sum E_b (the mean of the midpoints where no
  // break stored energy).
  Vec2 location() const;
  double scalarMoment() const { return polycrack::scalarMoment(moment); }
  double magnitude() const { return momentMagnitude(scalarMoment()); }
};

// The events of a sequence of breaks, clustered as they come (Hazzard and Young 2000): break b
// joins the event of the nearest earlier break b' with t_b - t_b' <= T_c and |x_b - x_b'| <= r_c
// (the earliest of equally near ones); without one it starts a new event. Events never merge, so
// an event's count is known at its first break; an event is closed at time t (no later break can
// join it) once t - (its last break's time) >= T_c.
class EventCatalogue {
 public:
  EventCatalogue() = default;
  explicit EventCatalogue(EmissionWindow window) : window_(window) {}

  // Clusters the breaks not yet seen: breaks[seen .. size). `breaks` grows by appending only.
  void update(std::span<const BondBreak> breaks);
  void clear();

  const EmissionWindow& window() const { return window_; }
  const std::vector<EmissionEvent>& events() const { return events_; }
  // The event of each break seen, in the order of the breaks.
  const std::vector<std::uint32_t>& eventOfBreak() const { return eventOfBreak_; }
  bool closed(const EmissionEvent& event, double time) const { return time - event.lastTime >= window_.time; }
  // Aki's b of the magnitudes of the last `count` events closed at `time` (akiBValue); NaN while
  // fewer are closed.
  double bValue(double time, std::size_t count) const;

 private:
  EmissionWindow window_;
  std::vector<EmissionEvent> events_;
  std::vector<std::uint32_t> eventOfBreak_;
  // The breaks that may still be joined (within T_c of the newest), from recentFirst_ on.
  std::vector<std::uint32_t> recent_;
  std::size_t recentFirst_ = 0;
  mutable std::vector<double> magnitudes_;  // scratch of bValue
};

// The AE density at each point [events / m^2] (the foresight study's third score, docs/ensembles.md):
//   density(p) = #{events e : |x_e - p| <= r} / (pi r^2),
// the count of the events located (EmissionEvent::location) within `radius` r > 0 [m] of p over the
// circle's area; every event counts 1, whatever its energy. `density` has one entry per point.
void eventDensity(std::span<const EmissionEvent> events, std::span<const Vec2> points, double radius,
                  std::span<double> density);

// The magnitudes are binned to kMagnitudeBin (dM) for the b-value, as catalogues report them.
inline constexpr double kMagnitudeBin = 0.1;
// The completeness magnitude by maximum curvature (Wiemer and Wyss 2000): the centre of the most
// populated bin of width dM (bins centred on multiples of dM; the lower of equal ones). NaN without
// a finite magnitude.
double completenessMagnitude(std::span<const double> magnitudes);
// Aki's maximum-likelihood b (Aki 1965, Utsu's correction for binned magnitudes):
//   b = log10(e) / (mean(M_i >= M_c) - (M_c - dM / 2)),
// the mean of the binned magnitudes at or above the completeness magnitude M_c; its standard
// error is b / sqrt(N). NaN with fewer than 2 such magnitudes. Non-finite magnitudes are skipped.
struct BValueEstimate {
  double b = 0.0;
  double completeness = 0.0;  // M_c
  std::size_t count = 0;      // N, magnitudes at or above M_c
};
BValueEstimate akiBValue(std::span<const double> magnitudes);

}  // namespace polycrack
