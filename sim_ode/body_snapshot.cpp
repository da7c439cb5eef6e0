// Saving and restoring the state of ODE bodies (sim_ode/body_snapshot.h).
#include "sim_ode/body_snapshot.h"

#include <algorithm>

namespace hexapod::sim {

BodySnapshot::BodySnapshot(std::vector<dBodyID> bodies)
    : bodies_(std::move(bodies)), states_(bodies_.size()) {}

void BodySnapshot::Save() {
  for (size_t i = 0; i < bodies_.size(); ++i) {
    State& s = states_[i];
    dBodyCopyPosition(bodies_[i], s.position);
    dBodyCopyQuaternion(bodies_[i], s.orientation);
    std::copy_n(dBodyGetLinearVel(bodies_[i]), 3, s.linear_velocity);
    std::copy_n(dBodyGetAngularVel(bodies_[i]), 3, s.angular_velocity);
  }
}

void BodySnapshot::Restore() const {
  for (size_t i = 0; i < bodies_.size(); ++i) {
    const State& s = states_[i];
    dBodySetPosition(bodies_[i], s.position[0], s.position[1], s.position[2]);
    dBodySetQuaternion(bodies_[i], s.orientation);
    dBodySetLinearVel(bodies_[i], s.linear_velocity[0], s.linear_velocity[1], s.linear_velocity[2]);
    dBodySetAngularVel(bodies_[i], s.angular_velocity[0], s.angular_velocity[1],
                       s.angular_velocity[2]);
  }
}

}  // namespace hexapod::sim
