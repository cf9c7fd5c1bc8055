#include "polycrack/integrate/rigid_rotation.hpp"

namespace polycrack {

void rigidHalfKickAndDrift(const RigidBodyArrays& bodies, std::size_t first, std::size_t last, double dt_s,
                           Vec3 gravity) {
  const double h = 0.5 * dt_s;
  for (std::size_t i = first; i < last; ++i) {
    kickRigidParticle(bodies, i, h, gravity);
    driftRigidParticle(bodies, i, dt_s);
  }
}

void rigidHalfKick(const RigidBodyArrays& bodies, std::size_t first, std::size_t last, double dt_s,
                   Vec3 gravity) {
  const double h = 0.5 * dt_s;
  for (std::size_t i = first; i < last; ++i) kickRigidParticle(bodies, i, h, gravity);
}

}  // namespace polycrack
