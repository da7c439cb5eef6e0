#include "teleop/gamepad_layout.h"

#include <algorithm>

#include "teleop/device_numbers.h"

namespace hexapod::teleop {

using internal::Clamp;

namespace {

constexpr std::array<std::string_view, kNumAxes> kAxisNames = {
    "leftx", "lefty", "rightx", "righty", "lefttrigger", "righttrigger"};
constexpr std::array<std::string_view, kNumButtons> kButtonNames = {"a",
                                                                    "b",
                                                                    "x",
                                                                    "y",
                                                                    "back",
                                                                    "guide",
                                                                    "start",
                                                                    "leftstick",
                                                                    "rightstick",
                                                                    "leftshoulder",
                                                                    "rightshoulder",
                                                                    "dpup",
                                                                    "dpdown",
                                                                    "dpleft",
                                                                    "dpright",
                                                                    "misc1",
                                                                    "paddle1",
                                                                    "paddle2",
                                                                    "paddle3",
                                                                    "paddle4",
                                                                    "touchpad"};

}  // namespace

std::string_view AxisName(int axis) {
  return (axis >= 0 && axis < kNumAxes) ? kAxisNames[axis] : std::string_view("?");
}
std::string_view ButtonName(int button) {
  return (button >= 0 && button < kNumButtons) ? kButtonNames[button] : std::string_view("?");
}
std::optional<int> AxisFromName(std::string_view name) {
  for (int i = 0; i < kNumAxes; ++i)
    if (kAxisNames[i] == name) return i;
  return std::nullopt;
}
std::optional<int> ButtonFromName(std::string_view name) {
  for (int i = 0; i < kNumButtons; ++i)
    if (kButtonNames[i] == name) return i;
  return std::nullopt;
}

double NormalizeStickAxis(int raw) { return Clamp(raw / 32767.0, -1.0, 1.0); }
double NormalizeTriggerAxis(int raw) { return Clamp(raw / 32767.0, 0.0, 1.0); }

}  // namespace hexapod::teleop
