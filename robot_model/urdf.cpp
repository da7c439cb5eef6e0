// The robot description as URDF (urdf.h): Table I's fixed parts as joint origins, the
// simulator's masses and shapes.

#include "robot_model/urdf.h"

#include <array>
#include <charconv>
#include <numbers>
#include <sstream>

#include "robot_model/kinematics.h"

namespace hexapod {
namespace {

constexpr double kHalfPi = std::numbers::pi / 2;

// Shortest text that reads back to the same double ("0.045", "1.5707963267948966").
std::string Num(double v) {
  if (v == 0) return "0";  // also -0
  std::array<char, 32> buf{};
  auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), end);
}

std::string Triple(double a, double b, double c) { return Num(a) + " " + Num(b) + " " + Num(c); }

struct Origin {
  double x = 0, y = 0, z = 0, roll = 0, pitch = 0, yaw = 0;
};

std::string OriginTag(const Origin& o) {
  return "<origin xyz=\"" + Triple(o.x, o.y, o.z) + "\" rpy=\"" + Triple(o.roll, o.pitch, o.yaw) +
         "\"/>";
}

// A cylinder, a sphere: the geometry part of <visual> and <collision>.
std::string Cylinder(double radius, double length) {
  return "<cylinder radius=\"" + Num(radius) + "\" length=\"" + Num(length) + "\"/>";
}
std::string Sphere(double radius) { return "<sphere radius=\"" + Num(radius) + "\"/>"; }

// One shape as both a visual (with `material`) and a collision element.
void Shape(std::ostringstream& os, const Origin& at, const std::string& geometry,
           const std::string& material) {
  os << "    <visual>\n      " << OriginTag(at) << "\n      <geometry>" << geometry
     << "</geometry>\n      <material name=\"" << material << "\"/>\n    </visual>\n";
  os << "    <collision>\n      " << OriginTag(at) << "\n      <geometry>" << geometry
     << "</geometry>\n    </collision>\n";
}

void Inertial(std::ostringstream& os, const Origin& at, double mass, double ixx, double iyy,
              double izz) {
  os << "    <inertial>\n      " << OriginTag(at) << "\n      <mass value=\"" << Num(mass)
     << "\"/>\n      <inertia ixx=\"" << Num(ixx) << "\" ixy=\"0\" ixz=\"0\" iyy=\"" << Num(iyy)
     << "\" iyz=\"0\" izz=\"" << Num(izz) << "\"/>\n    </inertial>\n";
}

// Opens a link that is a capsule from its frame's origin along +x for `length`: its inertia
// about the middle, its shape as a cylinder and two end spheres. The caller closes it.
void OpenCapsuleLink(std::ostringstream& os, const std::string& name, const LinkDescription& link,
                     double length) {
  const CapsuleInertia in = CapsuleInertiaOf(link.mass_kg, link.radius_m, length);
  os << "  <link name=\"" << name << "\">\n";
  Inertial(os, {.x = length / 2}, link.mass_kg, in.axial, in.transverse, in.transverse);
  Shape(os, {.x = length / 2, .pitch = kHalfPi}, Cylinder(link.radius_m, length), "link");
  Shape(os, {}, Sphere(link.radius_m), "link");
  Shape(os, {.x = length}, Sphere(link.radius_m), "link");
}

// A joint; `limits_of` is the joint (0 hip, 1 knee, 2 ankle) of a revolute one about its z
// axis, with the description's limits, the servo's stall torque and no-load speed; -1: fixed.
void Joint(std::ostringstream& os, const RobotDescription& robot, const std::string& name,
           const std::string& parent, const std::string& child, const Origin& origin,
           int limits_of) {
  os << "  <joint name=\"" << name << "\" type=\"" << (limits_of < 0 ? "fixed" : "revolute")
     << "\">\n    <parent link=\"" << parent << "\"/>\n    <child link=\"" << child << "\"/>\n    "
     << OriginTag(origin) << "\n";
  if (limits_of >= 0) {
    os << "    <axis xyz=\"0 0 1\"/>\n    <limit lower=\"" << Num(robot.joint_min_rad[limits_of])
       << "\" upper=\"" << Num(robot.joint_max_rad[limits_of]) << "\" effort=\""
       << Num(robot.servo.stall_torque_nm) << "\" velocity=\""
       << Num(robot.servo.no_load_speed_rad_s) << "\"/>\n";
  }
  os << "  </joint>\n";
}

void Leg(std::ostringstream& os, const RobotDescription& robot, int leg) {
  const LegKinematics kin(robot, leg);
  const std::string n = "leg" + std::to_string(leg + 1) + "_";
  const Eigen::Vector3d hip = kin.hip_position();

  // legN_coxa: frame H turned by Theta1; the coxa runs along x to the knee axis.
  Joint(os, robot, n + "hip", "base_link", n + "coxa",
        {.x = hip.x(), .y = hip.y(), .z = hip.z(), .yaw = kin.mount_angle()}, 0);
  OpenCapsuleLink(os, n + "coxa", robot.coxa, robot.L(3));
  os << "  </link>\n";

  // legN_femur: frame K turned by Theta2; the femur runs along x to the ankle axis.
  Joint(os, robot, n + "knee", n + "coxa", n + "femur", {.x = robot.L(3), .roll = kHalfPi}, 1);
  OpenCapsuleLink(os, n + "femur", robot.femur, robot.L(4));
  os << "  </link>\n";

  // legN_tibia: frame A turned by Theta3 - 90 deg; the tibia runs along x to the foot bend,
  // the foot segment from there along -y (row 6) to the foot centre.
  Joint(os, robot, n + "ankle", n + "femur", n + "tibia", {.x = robot.L(4), .yaw = -kHalfPi}, 2);
  OpenCapsuleLink(os, n + "tibia", robot.tibia, robot.L(5));
  if (robot.L(6) > 0)
    Shape(os, {.x = robot.L(5), .y = -robot.L(6) / 2, .roll = kHalfPi},
          Cylinder(robot.tibia.radius_m, robot.L(6)), "link");
  os << "  </link>\n";

  // legN_foot: frame F2, the foot centre; the rubber sphere (massless, as in the simulator).
  Joint(os, robot, n + "foot_mount", n + "tibia", n + "foot",
        {.x = robot.L(5), .y = -robot.L(6), .yaw = -kHalfPi}, -1);
  os << "  <link name=\"" << n << "foot\">\n";
  Shape(os, {}, Sphere(robot.foot_radius_m), "foot");
  os << "  </link>\n";
}

}  // namespace

CapsuleInertia CapsuleInertiaOf(double mass_kg, double radius_m, double length_m) {
  const double r = radius_m, l = length_m;
  const double cylinder = std::numbers::pi * r * r * l;          // volumes
  const double caps = 4.0 / 3.0 * std::numbers::pi * r * r * r;  // both half-spheres
  const double density = mass_kg / (cylinder + caps);
  const double m1 = cylinder * density, m2 = caps * density;
  return {.axial = (0.5 * m1 + 0.4 * m2) * r * r,
          .transverse = m1 * (0.25 * r * r + l * l / 12.0) +
                        m2 * (0.4 * r * r + 0.375 * r * l + 0.25 * l * l)};
}

std::string RobotUrdf(const RobotDescription& robot) {
  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n"
     << "<!-- " << robot.name
     << ": generated by hexapod-kin urdf from the robot description. Frames and joint angles "
        "are those of Table I (robot_model/kinematics.h, robot_model/urdf.h). -->\n"
     << "<robot name=\"" << robot.name << "\">\n"
     << "  <material name=\"body\"><color rgba=\"0.25 0.27 0.32 1\"/></material>\n"
     << "  <material name=\"link\"><color rgba=\"0.85 0.55 0.15 1\"/></material>\n"
     << "  <material name=\"foot\"><color rgba=\"0.1 0.1 0.1 1\"/></material>\n";
  // base_link: the centre frame C, in the middle of the body plate.
  const auto& in = robot.body_inertia_kg_m2;
  os << "  <link name=\"base_link\">\n";
  Inertial(os, {}, robot.body_mass_kg, in[0], in[1], in[2]);
  Shape(os, {}, Cylinder(robot.body_radius_m, robot.body_thickness_m), "body");
  os << "  </link>\n";
  for (int leg = 0; leg < kNumLegs; ++leg) Leg(os, robot, leg);
  os << "</robot>\n";
  return os.str();
}

}  // namespace hexapod
