#pragma once

// The state of a set of ODE bodies (position, orientation, velocities), saved before a step
// and put back to solve the same step again (sim_model.cpp: the servo rows).

#include <ode/ode.h>

#include <vector>

namespace hexapod::sim {

class BodySnapshot {
 public:
  explicit BodySnapshot(std::vector<dBodyID> bodies);
  void Save();
  /// Puts every body back where Save() found it. (ODE renormalises the quaternion on the way,
  /// so the orientation may differ from the saved one in its last bit.)
  void Restore() const;

 private:
  struct State {
    dVector3 position, linear_velocity, angular_velocity;
    dQuaternion orientation;
  };
  std::vector<dBodyID> bodies_;
  std::vector<State> states_;
};

}  // namespace hexapod::sim
