#include "polycrack/sim/body_control.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "polycrack/model/system.hpp"

namespace polycrack {

void gripParticles(System& s, std::size_t body, std::vector<std::uint32_t> particles) {
  if (body >= s.bodies.size()) throw std::invalid_argument("grip: body " + std::to_string(body) + " does not exist");
  if (s.gravity.x != 0.0 || s.gravity.y != 0.0) {
    throw std::invalid_argument("grip: a System with gravity cannot glue particles to a body");
  }
  std::sort(particles.begin(), particles.end());
  particles.erase(std::unique(particles.begin(), particles.end()), particles.end());
  for (std::uint32_t i : particles) {
    if (i >= s.particleCount()) throw std::invalid_argument("grip: particle " + std::to_string(i) + " does not exist");
    for (const Body& other : s.bodies) {
      if (std::binary_search(other.gripped.begin(), other.gripped.end(), i)) {
        throw std::invalid_argument("grip: particle " + std::to_string(i) + " is gripped already by '" + other.name + "'");
      }
    }
  }
  Body& b = s.bodies[body];
  for (std::uint32_t i : particles) {
    s.inverseMass[i] = 0.0;
    s.inverseInertia[i] = 0.0;
    s.velocity[i] = b.velocity;
    s.angularVelocity[i] = 0.0;
  }
  std::vector<std::uint32_t> merged;
  std::merge(b.gripped.begin(), b.gripped.end(), particles.begin(), particles.end(), std::back_inserter(merged));
  b.gripped = std::move(merged);
}

void addGripReactions(System& s) {
  for (Body& b : s.bodies) {
    for (std::uint32_t i : b.gripped) b.reaction += s.force[i];
  }
}

void updateBodyControls(System& s) {
  for (Body& b : s.bodies) {
    switch (b.control.kind) {
      case BodyControlKind::Fixed: b.velocity = {}; break;
      case BodyControlKind::Velocity: b.velocity = b.control.velocity; break;
      case BodyControlKind::Servo: {
        ServoControl& servo = b.control.servo;
        const double leader = servo.follow >= 0 ? s.bodies[static_cast<std::size_t>(servo.follow)].axialForce() : 0.0;
        const double speed = servoSpeed(servo, b.axialForce(), leader, s.timeStep, &servo.filteredForce,
                                        &servo.filteredFollowForce);
        b.velocity = speed * b.axis;
        break;
      }
    }
    for (std::uint32_t i : b.gripped) {
      s.velocity[i] = b.velocity;
      s.angularVelocity[i] = 0.0;
    }
  }
}

void prescribeBodyVelocity(System& s, std::size_t body, Vec2 velocity) {
  Body& b = s.bodies[body];
  b.control.velocity = velocity;
  b.velocity = velocity;
  for (std::uint32_t i : b.gripped) {
    s.velocity[i] = velocity;
    s.angularVelocity[i] = 0.0;
  }
}

}  // namespace polycrack
