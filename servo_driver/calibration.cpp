#include "servo_driver/calibration.h"

#include <toml++/toml.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "robot_model/data_files.h"
#include "robot_model/joint_names.h"
#include "servo_driver/control_table.h"

namespace hexapod::servo {
namespace {

constexpr double kServoTicksPerRad = xl430::kTicksPerRevolution / (2.0 * std::numbers::pi);

[[noreturn]] void Demand(const char* what) {
  std::fprintf(stderr, "servo_driver/calibration: broken invariant: %s\n", what);
  std::abort();
}

std::string Num(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

class Reader {
 public:
  explicit Reader(std::string_view source) : source_(source) {}

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    throw ConfigError(std::string(source_) + ": key '" + key + "': " + what);
  }

  double Number(const toml::node& node, const std::string& key) const {
    auto v = node.value<double>();
    if (!v) Fail(key, "must be a number");
    if (!std::isfinite(*v)) Fail(key, "must be finite, got " + Num(*v));
    return *v;
  }

  int64_t Integer(const toml::node& node, const std::string& key) const {
    auto v = node.value_exact<int64_t>();
    if (!v) Fail(key, "must be an integer");
    return *v;
  }

 private:
  std::string_view source_;
};

}  // namespace

double JointCalibration::Clamp(double rad) const {
  if (!std::isfinite(rad)) Demand("Clamp of a non-finite angle");
  return std::min(std::max(rad, min_rad), max_rad);
}

int32_t JointCalibration::RadToTicks(double rad) const {
  const double ticks = zero_offset_ticks + direction * ticks_per_rad * Clamp(rad);
  const long rounded = std::lround(ticks);
  // The loader guarantees both limits map into the goal range; keep it true regardless.
  return static_cast<int32_t>(std::min<long>(std::max<long>(rounded, 0), xl430::kMaxGoalTicks));
}

double JointCalibration::TicksToRad(int64_t ticks) const {
  return static_cast<double>(ticks - zero_offset_ticks) / (direction * ticks_per_rad);
}

double JointCalibration::VelocityToRadPerS(int64_t units) const {
  // Servo shaft rad/s, then through the ratio between servo ticks and joint ticks.
  const double servo_rad_s = static_cast<double>(units) * xl430::kVelocityUnitRadPerS;
  return direction * servo_rad_s * kServoTicksPerRad / ticks_per_rad;
}

double JointCalibration::LoadToNm(int64_t units, double stall_torque_nm) const {
  const double servo_nm = static_cast<double>(units) * xl430::kLoadUnitFraction * stall_torque_nm;
  return direction * servo_nm * ticks_per_rad / kServoTicksPerRad;
}

std::vector<uint8_t> Calibration::Ids() const {
  std::vector<uint8_t> ids;
  for (const auto& j : joints) ids.push_back(j.id);
  return ids;
}

int Calibration::JointOfId(uint8_t id) const {
  for (int i = 0; i < kNumJoints; ++i) {
    if (joints[i].id == id) return i;
  }
  return -1;
}

std::string JointName(int joint) {
  return "leg" + std::to_string(joint / kJointsPerLeg + 1) + "." +
         kJointKindNames[joint % kJointsPerLeg];
}

Calibration ParseCalibration(std::string_view toml_text, std::string_view source,
                             const RobotDescription& robot) {
  const Reader r(source);
  toml::table root;
  try {
    root = toml::parse(toml_text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << source << ": TOML error: " << e.description() << " (line " << e.source().begin.line
       << ")";
    throw ConfigError(os.str());
  }

  // Top level: [defaults] and leg1..leg6, nothing else.
  for (const auto& [k, v] : root) {
    const std::string key(k.str());
    bool known = key == "defaults";
    for (int leg = 1; leg <= kNumLegs; ++leg) known = known || key == "leg" + std::to_string(leg);
    if (!known) r.Fail(key, "unknown table (expected defaults, leg1 .. leg6)");
    if (!v.is_table()) r.Fail(key, "must be a table");
  }

  const toml::table* defaults = root["defaults"].as_table();
  if (defaults) {
    for (const auto& [k, v] : *defaults) {
      const std::string key(k.str());
      if (key != "direction" && key != "zero_offset" && key != "ticks_per_radian") {
        r.Fail("defaults." + key,
               "unknown key (defaults may set direction, zero_offset, "
               "ticks_per_radian)");
      }
    }
  }

  Calibration cal;
  cal.source = std::string(source);
  std::map<int64_t, std::string> ids;
  for (int joint = 0; joint < kNumJoints; ++joint) {
    const std::string name = JointName(joint);
    const int kind = joint % kJointsPerLeg;
    const toml::table* table = root.at_path(name).as_table();
    if (!table) r.Fail(name, "missing (every joint needs a table with at least its id)");
    for (const auto& [k, v] : *table) {
      const std::string key(k.str());
      if (key != "id" && key != "direction" && key != "zero_offset" && key != "min" &&
          key != "max" && key != "ticks_per_radian") {
        r.Fail(name + "." + key,
               "unknown key (expected id, direction, zero_offset, min, max, "
               "ticks_per_radian)");
      }
    }
    // A key from the joint's table, else from [defaults]; returns the key name it came from.
    auto lookup = [&](const char* key, std::string* where) -> const toml::node* {
      if (const toml::node* n = table->get(key)) {
        *where = name + "." + key;
        return n;
      }
      if (defaults) {
        if (const toml::node* n = defaults->get(key)) {
          *where = std::string("defaults.") + key;
          return n;
        }
      }
      *where = name + "." + key;
      return nullptr;
    };

    JointCalibration& j = cal.joints[joint];
    j.name = name;
    std::string where;

    const toml::node* id_node = table->get("id");
    if (!id_node) r.Fail(name + ".id", "missing");
    const int64_t id = r.Integer(*id_node, name + ".id");
    if (id < 1 || id > 252) r.Fail(name + ".id", "must be in 1..252, got " + std::to_string(id));
    if (auto [it, fresh] = ids.emplace(id, name); !fresh) {
      r.Fail(name + ".id", "duplicate id " + std::to_string(id) + " (also " + it->second + ")");
    }
    j.id = static_cast<uint8_t>(id);

    const toml::node* dir = lookup("direction", &where);
    if (!dir) r.Fail(where, "missing");
    const int64_t d = r.Integer(*dir, where);
    if (d != 1 && d != -1) r.Fail(where, "must be 1 or -1, got " + std::to_string(d));
    j.direction = static_cast<int>(d);

    const toml::node* zero = lookup("zero_offset", &where);
    if (!zero) r.Fail(where, "missing");
    const int64_t z = r.Integer(*zero, where);
    if (z < 0 || z > xl430::kMaxGoalTicks) {
      r.Fail(where, "must be in 0..4095 ticks, got " + std::to_string(z));
    }
    j.zero_offset_ticks = static_cast<int>(z);

    const toml::node* tpr = lookup("ticks_per_radian", &where);
    if (!tpr) r.Fail(where, "missing");
    j.ticks_per_rad = r.Number(*tpr, where);
    if (!(j.ticks_per_rad > 0)) r.Fail(where, "must be > 0, got " + Num(j.ticks_per_rad));

    const double lo = robot.joint_min_rad[kind];
    const double hi = robot.joint_max_rad[kind];
    j.min_rad = lo;
    j.max_rad = hi;
    if (const toml::node* n = table->get("min")) j.min_rad = r.Number(*n, name + ".min");
    if (const toml::node* n = table->get("max")) j.max_rad = r.Number(*n, name + ".max");
    if (j.min_rad < lo) {
      r.Fail(name + ".min", Num(j.min_rad) + " rad is below the robot description's " +
                                kJointKindNames[kind] + " limit " + Num(lo) + " rad (" +
                                robot.source + ")");
    }
    if (j.max_rad > hi) {
      r.Fail(name + ".max", Num(j.max_rad) + " rad is above the robot description's " +
                                kJointKindNames[kind] + " limit " + Num(hi) + " rad (" +
                                robot.source + ")");
    }
    if (!(j.min_rad < j.max_rad)) {
      r.Fail(name + ".max",
             "must be above min, got min " + Num(j.min_rad) + " max " + Num(j.max_rad));
    }
    for (const char* key : {"min", "max"}) {
      const double rad = key[1] == 'i' ? j.min_rad : j.max_rad;
      const double ticks = j.zero_offset_ticks + j.direction * j.ticks_per_rad * rad;
      if (ticks < 0 || ticks > xl430::kMaxGoalTicks) {
        r.Fail(name + "." + key, Num(rad) + " rad is " + Num(ticks) +
                                     " ticks, outside the servo's 0..4095 (check zero_offset, "
                                     "direction, ticks_per_radian)");
      }
    }
  }
  return cal;
}

Calibration LoadCalibration(const std::string& path, const RobotDescription& robot) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot read the calibration file");
  std::stringstream s;
  s << in.rdbuf();
  return ParseCalibration(s.str(), path, robot);
}

std::string DefaultCalibrationPath() {
  return DataFile("servo/calibration.toml", "HEXAPOD_SERVO_CALIBRATION");
}

}  // namespace hexapod::servo
