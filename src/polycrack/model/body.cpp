#include "polycrack/model/body.hpp"

#include <algorithm>

namespace polycrack {

const char* bodyControlName(BodyControlKind kind) {
  switch (kind) {
    case BodyControlKind::Fixed: return "fixed";
    case BodyControlKind::Velocity: return "velocity";
    case BodyControlKind::Servo: return "servo";
  }
  return "unknown";
}

double servoSpeed(const ServoControl& law, double measured, double leader, double dt, double* filteredForce,
                  double* filteredFollowForce) {
  const double blend = law.filterTime > 0.0 ? std::min(dt / law.filterTime, 1.0) : 1.0;
  *filteredForce += blend * (measured - *filteredForce);
  double target = law.targetForce;
  if (law.follow >= 0) {
    *filteredFollowForce += blend * (leader - *filteredFollowForce);
    target += law.followRatio * *filteredFollowForce;
  }
  return std::clamp(law.gain * (target - *filteredForce), -law.maxSpeed, law.maxSpeed);
}

double servoGain(double stiffness, double relaxationTime) { return 1.0 / (stiffness * relaxationTime); }

}  // namespace polycrack
