#pragma once

// The joints' names, one spelling for every tool. Joint j (0..17, leg 1..6, each hip, knee,
// ankle) is "leg1_hip" .. "leg6_ankle", the joint names of the URDF export.

#include <array>
#include <string>

namespace hexapod {

inline constexpr std::array<const char*, 3> kJointKindNames = {"hip", "knee", "ankle"};

/// "leg<N>_<kind>" of joint `joint` (0..17).
inline std::string JointName(int joint) {
  return "leg" + std::to_string(joint / 3 + 1) + "_" + kJointKindNames[joint % 3];
}

}  // namespace hexapod
