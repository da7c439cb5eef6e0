#include "servo_driver/identify_run.h"

#include <algorithm>
#include <cmath>

#include "servo_driver/control_table.h"

namespace hexapod::servo::identify {
namespace {

namespace xl = hexapod::xl430;
constexpr int kMaxConsecutiveFailures = 50;
constexpr double kSettleAtEndS = 0.3;
constexpr int64_t kSlowReadUs = 200;  // beyond the median round trip: a late read
// Instruction packets: Read (address, length) and Write of a 4-byte value, bytes.
constexpr size_t kReadRequestBytes = 14, kWrite4RequestBytes = 16;

// When the servo acted on a request sent at `before` and answered by `after`: when its last
// byte arrived, the wire time after the start but not after the answer (a pty has no wire).
// Not BusClient::last_request_end_us: that is never earlier than the previous request's end
// at the nominal baud, which runs ahead of a faster line.
int64_t ActedAt(const BusClient& c, int64_t before, int64_t after, size_t request_bytes) {
  return before + std::min(c.WireUs(request_bytes), after - before);
}

std::optional<int64_t> ReadField(BusClient& c, uint8_t id, const xl::Field& f) {
  const auto r = c.Read(id, f.address, f.size);
  if (!r) return std::nullopt;
  return dxl::DecodeValue(r->data, 0, f.size, f.is_signed);
}

bool WriteField(BusClient& c, uint8_t id, const xl::Field& f, int64_t value) {
  return c.Write(id, f.address, dxl::EncodeValue(value, f.size)).has_value();
}

// Reads whose round trip took much longer than usual (the process or the line was held up)
// have an uncertain time: dropped.
void DropSlowReads(const std::vector<int64_t>& took, Record* r) {
  if (took.size() != r->positions.size() || took.empty()) return;
  std::vector<int64_t> sorted = took;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const int64_t limit = sorted[sorted.size() / 2] + kSlowReadUs;
  std::vector<TimedTicks> kept;
  for (size_t i = 0; i < took.size(); ++i) {
    if (took[i] <= limit) kept.push_back(r->positions[i]);
  }
  r->positions = std::move(kept);
}

}  // namespace

servo_model::Params StartParams(const RobotDescription& robot, int joint, const TableGains& t) {
  servo_model::Params p = servo_model::Params::FromDescription(robot, joint % kJointsPerLeg);
  p.p_gain = t.p;
  p.i_gain = t.i;
  p.d_gain = t.d;
  p.ff1_gain = t.ff1;
  p.ff2_gain = t.ff2;
  p.pwm_limit = std::clamp(t.pwm_limit, 0, servo_model::kPwmFullScale);
  return p;
}

bool RunJoint(BusClient& client, ServoBus& bus, const JointCalibration& cal, const Plan& plan,
              JointRun* out, std::string* error) {
  const uint8_t id = cal.id;
  const std::string who = cal.name + " (servo " + std::to_string(id) + ")";
  *out = JointRun{};
  out->id = id;
  if (!client.Ping(id)) {
    *error = who + " does not answer";
    return false;
  }
  const auto hw = ReadField(client, id, xl::kHardwareErrorStatus);
  const auto mode = ReadField(client, id, xl::kOperatingMode);
  const auto torque = ReadField(client, id, xl::kTorqueEnable);
  const auto gains = client.Read(id, xl::kPositionDGain.address, 12);  // D I P - FF2 FF1
  const auto pwm = ReadField(client, id, xl::kPwmLimit);
  const auto present = ReadField(client, id, xl::kPresentPosition);
  if (!hw || !mode || !torque || !gains || !pwm || !present) {
    *error = who + ": could not read its control table";
    return false;
  }
  if (*hw != 0) {
    *error = who + " reports hardware error " + std::to_string(*hw) + " (reboot it first)";
    return false;
  }
  if (*mode != 3) {
    *error = who + " is in operating mode " + std::to_string(*mode) + ", not position control (3)";
    return false;
  }
  auto gain = [&](size_t offset) {
    return static_cast<int>(dxl::DecodeValue(gains->data, offset, 2, false));
  };
  out->table = {gain(4), gain(2), gain(0), gain(10), gain(8), static_cast<int>(*pwm)};
  out->start_rad = cal.TicksToRad(*present);
  out->direction = ChooseDirection(out->start_rad, plan.span_rad, cal.min_rad, cal.max_rad);
  if (out->direction == 0) {
    *error = who + " at " + std::to_string(out->start_rad) + " rad has no room for " +
             std::to_string(plan.span_rad) + " rad within [" + std::to_string(cal.min_rad) + ", " +
             std::to_string(cal.max_rad) + "]: move it nearer the middle";
    return false;
  }
  const bool was_on = *torque == 1;
  // Hold where it stands, clear a tripped watchdog (it refuses goals), then torque on.
  const int32_t start_ticks = cal.RadToTicks(out->start_rad);
  if (!WriteField(client, id, xl::kBusWatchdog, 0) ||
      !WriteField(client, id, xl::kGoalPosition, start_ticks) ||
      (!was_on && !WriteField(client, id, xl::kTorqueEnable, 1))) {
    *error = who + ": torque-on was refused";
    return false;
  }

  const int64_t t0 = bus.NowUs();
  Record& r = out->record;
  r.fit_from_us = t0 + std::llround(plan.fit_from_s * 1e6);
  r.goals.push_back({t0, start_ticks});
  int64_t last_goal = start_ticks;
  int consecutive = 0;
  bool ok = true;
  std::vector<int64_t> took;  // each read's round trip, us
  const int64_t end_us = t0 + std::llround((plan.duration_s + kSettleAtEndS) * 1e6);
  for (int64_t now = t0; now < end_us; now = bus.NowUs()) {
    const double t = (now - t0) * 1e-6;
    const int32_t goal =
        t > plan.duration_s
            ? start_ticks
            : cal.RadToTicks(out->start_rad + out->direction * GoalOffsetAt(plan, t));
    bool good = true;
    if (goal != last_goal) {
      const int64_t before = bus.NowUs();
      if (WriteField(client, id, xl::kGoalPosition, goal)) {
        r.goals.push_back({ActedAt(client, before, bus.NowUs(), kWrite4RequestBytes), goal});
        last_goal = goal;
      } else {
        good = false;
      }
    }
    const int64_t before = bus.NowUs();
    if (const auto pos = ReadField(client, id, xl::kPresentPosition)) {
      const int64_t after = bus.NowUs();
      r.positions.push_back({ActedAt(client, before, after, kReadRequestBytes), *pos});
      took.push_back(after - before);
    } else {
      good = false;
    }
    if (!good) ++out->failed;
    consecutive = good ? 0 : consecutive + 1;
    if (client.port_lost() || consecutive > kMaxConsecutiveFailures) {
      *error = who + (client.port_lost() ? ": the port was lost" : ": stopped answering");
      ok = false;
      break;
    }
  }
  out->elapsed_us = bus.NowUs() - t0;
  DropSlowReads(took, &r);
  if (!client.port_lost()) {
    WriteField(client, id, xl::kGoalPosition, start_ticks);
    if (!was_on) WriteField(client, id, xl::kTorqueEnable, 0);
  }
  return ok;
}

}  // namespace hexapod::servo::identify
