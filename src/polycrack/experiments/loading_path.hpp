#pragma once
// A loading path (loading.displacement_path = [d_0, d_1, ..., d_{n-1}], m): the moving body of the
// test (Experiment::movingBody) travels to d_0, then to d_1, ... at loading.velocity v, towards
// each target from where it stands (a target below the current travel unloads), and after the
// last one loads on as a test without a path does. The servo-held bodies of the biaxial test keep
// their law. Segment k < n is the way to d_k, segment n the loading after the last target.
//
// The step (pathVelocity): with the travel u along the body's direction and the time step dt, a
// target more than v dt away is approached at the speed v; one within v dt is reached in this
// step exactly (speed (d_k - u) / dt), and the next step starts the next segment; a target equal
// to u is passed over. The body's speed never exceeds v.
//
// The run (experiments/lab_test): while the path runs, and after it until the travel passes the
// path's largest target, neither the collapse nor the post-peak state nor the strain limit is
// judged (an unloading is no failure; a reloading below the old load is no collapse).
//
// The cycles (pathCycles): every segment whose target lies below the one before is an unloading.
// For each, from the rows of series.csv:
// - peak load: the load of the last row before the unloading (the turn);
// - unloading stiffness: the slope of a least-squares line (analysis/linear_fit) through
//   (travel, load) of the unloading's rows whose load lies in [kFitLowFraction,
//   kFitHighFraction] of the peak load;
// - residual displacement: the travel at zero load: where the unloading's load first reaches zero
//   (linear between the two rows around it); where it ends above zero load, the zero-load
//   intercept of the unloading's fitted line (an extrapolation, which may lie below 0);
// - reloading stiffness: the same fit on the next segment that travels up (the loading after the
//   last target included), on its rows from its start up to the first whose load exceeds
//   kFitHighFraction of the peak load.
// A fit of fewer than kFitMinimumRows rows is NaN. The virgin stiffness is the reloading fit on
// segment 0, against the load of its last row.
//
// The Kaiser effect on each reloading (docs/emission.md), from the acoustic-emission events:
// - previous maximum load P_max: the largest load of the rows up to the turn;
// - the reloading branch: the time interval (t_a, t_b] from the last row before the next segment
//   that travels up (the end of the unloading) to that segment's last row (the end of the series
//   for the loading after the last target); resolved to the rows, as the segments are;
// - the AE onset: the first event whose first break lies on the branch, and its load P_AE (the
//   test's instantaneous load at that break, EmissionEvent::load);
// - the Felicity ratio FR = P_AE / P_max: 1 or more where the specimen stays silent until it passes
//   its previous maximum (the Kaiser effect), below 1 where emission resumes under it. NaN without
//   an event on the branch (and without events).
#include <cstddef>
#include <span>
#include <vector>

#include "polycrack/analysis/emission.hpp"
#include "polycrack/model/series.hpp"

namespace polycrack {

struct PathVelocity {
  double speed = 0.0;       // [m/s] along the body's direction; negative unloads
  std::size_t segment = 0;  // the segment after this step
};

// The speed of the moving body for the next step and the segment it ends on. `segment` <=
// path.size(); at path.size() the speed is `velocity` (the loading after the path).
PathVelocity pathVelocity(std::span<const double> path, std::size_t segment, double travel, double velocity,
                          double timeStep);

// The direction of a segment: +1 when its target is at or above the previous one (or 0 for
// segment 0), and for the segment after the last target; -1 otherwise.
double pathDirection(std::span<const double> path, std::size_t segment);

struct PathCycle {
  std::size_t segment = 0;            // the unloading segment
  double peakLoad = 0.0;              // [N] the load at the unloading's start
  double unloadingStiffness = 0.0;    // [N/m]; NaN when the window has too few rows
  double residualDisplacement = 0.0;  // [m] the travel at zero load (NaN without a fit)
  double reloadingStiffness = 0.0;    // [N/m]; NaN when the window has too few rows
  double previousMaxLoad = 0.0;       // [N] P_max, the largest load up to the turn
  double emissionOnsetLoad = 0.0;     // [N] P_AE, the load at the reloading's first event; NaN without one
  double felicityRatio = 0.0;         // [-] P_AE / P_max; NaN without an event on the reloading
};

inline constexpr double kFitLowFraction = 0.1;   // of the cycle's peak load
inline constexpr double kFitHighFraction = 0.5;  // of the cycle's peak load
inline constexpr std::size_t kFitMinimumRows = 3;

// From a series with the channels time_s, displacement_m, load_N and path_segment, and the events
// of the run in the order of their first break (empty: every Felicity ratio NaN).
std::vector<PathCycle> pathCycles(const Series& series, std::span<const double> path,
                                  std::span<const EmissionEvent> events = {});
// The fit on segment 0 against its last row's load [N/m]; NaN when too few rows.
double virginStiffness(const Series& series, std::span<const double> path);

}  // namespace polycrack
