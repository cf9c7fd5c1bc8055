#include "polycrack/model/body.hpp"

namespace polycrack {

const char* bodyControlName(BodyControlKind kind) {
  switch (kind) {
    case BodyControlKind::Fixed: return "fixed";
    case BodyControlKind::Velocity: return "velocity";
    case BodyControlKind::Servo: return "servo";
  }
  return "unknown";
}

double servoGain(double stiffness, double relaxationTime) { return 1.0 / (stiffness * relaxationTime); }

}  // namespace polycrack
