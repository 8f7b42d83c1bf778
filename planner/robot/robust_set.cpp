#include "planner/robot/robust_set.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "planner/robot/robot_model.hpp"
#include "planner/util/errors.hpp"
#include "planner/util/number_text.hpp"

namespace knotspan {

namespace {

// A closed interval of reals; products and squares give the exact range of the result over the operands'
// boxes (the operands independent).
struct Interval {
  double lo = 0.0, hi = 0.0;
  double centre() const { return 0.5 * (lo + hi); }
  double radius() const { return 0.5 * (hi - lo); }
};

Interval operator+(Interval a, Interval b) { return {a.lo + b.lo, a.hi + b.hi}; }
Interval operator+(Interval a, double b) { return {a.lo + b, a.hi + b}; }
Interval operator*(Interval a, Interval b) {
  const double p[] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  return {*std::min_element(p, p + 4), *std::max_element(p, p + 4)};
}
Interval square(Interval a) {
  const double l = a.lo * a.lo, h = a.hi * a.hi;
  if (a.lo <= 0.0 && a.hi >= 0.0) return {0.0, std::max(l, h)};
  return {std::min(l, h), std::max(l, h)};
}

double number(const std::string& text, const std::string& key, const std::string& spec,
              const std::string& field) {
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(x))
    throw_input_error("", field, key + "='" + text + "' in '" + spec + "' is not a finite number");
  return x;
}

// Symmetric 3x3 from the six components Ixx, Iyy, Izz, Ixy, Ixz, Iyz.
constexpr int kRow[6] = {0, 1, 2, 0, 0, 1}, kCol[6] = {0, 1, 2, 1, 2, 2};

// |c|^2 1 - c c^T: the second moment a unit point mass at c adds about the origin.
Eigen::Matrix3d point_moment(const Eigen::Vector3d& c) {
  return c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose();
}

}  // namespace

RobustSpec parse_robust_spec(const std::string& text, const std::string& field) {
  RobustSpec s;
  bool seen_com = false, seen_inertia = false, seen_friction = false, seen_headroom = false;
  if (text.empty()) throw_input_error("", field, "is empty (expected payload=LO..HI,inertia=P,...)");
  if (text.back() == ',') throw_input_error("", field, "'" + text + "' ends in a comma");
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos)
      throw_input_error("", field, "'" + item + "' in '" + text + "' is not KEY=VALUE");
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    const auto once = [&](bool& seen) {
      if (seen) throw_input_error("", field, "'" + key + "' is given twice in '" + text + "'");
      seen = true;
    };
    if (key == "payload") {
      once(s.has_payload);
      const std::size_t dots = value.find("..");
      if (dots == std::string::npos)
        throw_input_error("", field, "payload='" + value + "' is not a range LO..HI (kg)");
      s.payload_min_kg = number(value.substr(0, dots), "payload", text, field);
      s.payload_max_kg = number(value.substr(dots + 2), "payload", text, field);
    } else if (key == "com") {
      once(seen_com);
      s.com_radius_m = number(value, key, text, field);
    } else if (key == "inertia") {
      once(seen_inertia);
      s.inertia_fraction = number(value, key, text, field);
    } else if (key == "friction") {
      once(seen_friction);
      s.friction_Nm = number(value, key, text, field);
    } else if (key == "headroom") {
      once(seen_headroom);
      s.headroom = number(value, key, text, field);
    } else {
      throw_input_error("", field,
                        "unknown key '" + key + "' in '" + text + "' (payload, com, inertia, friction, headroom)");
    }
  }
  if (seen_com && !s.has_payload) throw_input_error("", field, "com= needs payload=LO..HI in '" + text + "'");
  check_robust_spec(s, field);
  if (!s.enabled())
    throw_input_error("", field, "'" + text + "' asks for no uncertainty (every range is zero)");
  return s;
}

void check_robust_spec(const RobustSpec& s, const std::string& field) {
  const auto bad = [&](const std::string& what) { throw_input_error("", field, what); };
  if (s.has_payload) {
    if (!(s.payload_min_kg >= 0.0 && s.payload_min_kg <= s.payload_max_kg && s.payload_max_kg <= kMaxLinkMass_kg))
      bad("payload=" + number_text(s.payload_min_kg) + ".." + number_text(s.payload_max_kg) +
          " is not a range 0 <= LO <= HI <= " + number_text(kMaxLinkMass_kg) + " kg");
    if (!(s.com_radius_m >= 0.0 && s.com_radius_m <= kMaxRobustComRadius_m))
      bad("com=" + number_text(s.com_radius_m) + " is outside [0, " + number_text(kMaxRobustComRadius_m) + "] m");
  }
  if (!(s.inertia_fraction >= 0.0 && s.inertia_fraction < 1.0))
    bad("inertia=" + number_text(s.inertia_fraction) + " is outside [0, 1) (a fraction of each link's mass)");
  if (!(s.friction_Nm >= 0.0 && s.friction_Nm <= kMaxRobustFriction_Nm))
    bad("friction=" + number_text(s.friction_Nm) + " is outside [0, " + number_text(kMaxRobustFriction_Nm) +
        "] N m");
  if (!(s.headroom >= 0.0 && s.headroom < 1.0))
    bad("headroom=" + number_text(s.headroom) + " is outside [0, 1) (a fraction of each torque limit)");
}

std::string robust_spec_text(const RobustSpec& s) {
  if (!s.enabled()) return "";
  std::string t;
  const auto add = [&](const std::string& item) { t += (t.empty() ? "" : ",") + item; };
  if (s.has_payload) {
    add("payload=" + exact_number_text(s.payload_min_kg) + ".." + exact_number_text(s.payload_max_kg));
    add("com=" + exact_number_text(s.com_radius_m));
  }
  if (s.inertia_fraction > 0.0) add("inertia=" + exact_number_text(s.inertia_fraction));
  if (s.friction_Nm > 0.0) add("friction=" + exact_number_text(s.friction_Nm));
  if (s.headroom > 0.0) add("headroom=" + exact_number_text(s.headroom));
  return t;
}

InertialParameters inertial_parameters(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& inertia_com) {
  InertialParameters p;
  p[0] = m;
  p.segment<3>(1) = m * c;
  const Eigen::Matrix3d I = inertia_com + m * point_moment(c);
  for (int k = 0; k < 6; ++k) p[4 + k] = I(kRow[k], kCol[k]);
  return p;
}

RobustSet robust_set(const RobotModel& robot, const RobustSpec& spec, const std::string& field) {
  check_robust_spec(spec, field);
  const int n = robot.dof();
  RobustSet set;
  set.spec = spec;
  set.centre.resize(n);
  set.half_width.resize(n);
  for (int j = 0; j < n; ++j) {
    const double limit = robust_torque_limit(robot.bodies[j].limits.effort, spec);
    if (!(limit > 0.0))
      throw_input_error("", field,
                        "friction=" + number_text(spec.friction_Nm) + " and headroom=" + number_text(spec.headroom) +
                            " leave no torque at joint " + robot.bodies[j].joint_name + " (limit " +
                            number_text(robot.bodies[j].limits.effort) + " N m)");
  }
  // The declared payload, in the TCP body's frame: taken out of that body so that only its links are scaled.
  const Payload& p0 = robot.payload;
  const Eigen::Matrix3d R = robot.links[robot.tcp_link].in_body.linear();
  const Eigen::Vector3d c0 = robot.tcp_in_body + R * p0.com_m;
  const Eigen::Matrix3d I0 = R * p0.inertia_kgm2 * R.transpose();
  const InertialParameters payload0 =
      p0.declared() ? inertial_parameters(p0.mass_kg, c0, I0) : InertialParameters::Zero();
  for (int b = 0; b < n; ++b) {
    const Body& body = robot.bodies[b];
    InertialParameters links = inertial_parameters(body.mass, body.com, body.inertia_com);
    if (b == robot.tcp_body) links -= payload0;
    set.centre[b] = links;
    // +-P on the mass and, with the CoM held, on m c; the second moment about the origin is the inertia about
    // the CoM plus m's point moment, each scaled by its own factor in [1-P, 1+P], so its components move by
    // up to P (|I_com| + |m S(c)|), not P |I_origin| (the off-diagonal terms can cancel in the sum).
    InertialParameters& w = set.half_width[b];
    w.setZero();
    const double m = links[0], P = spec.inertia_fraction;
    if (m > 0.0 && P > 0.0) {
      const Eigen::Vector3d c = links.segment<3>(1) / m;
      const Eigen::Matrix3d S = m * point_moment(c);
      Eigen::Matrix3d I_origin;
      for (int k = 0; k < 6; ++k) I_origin(kRow[k], kCol[k]) = I_origin(kCol[k], kRow[k]) = links[4 + k];
      const Eigen::Matrix3d I_com = I_origin - S;
      w[0] = P * m;
      w.segment<3>(1) = P * links.segment<3>(1).cwiseAbs();
      for (int k = 0; k < 6; ++k)
        w[4 + k] = P * (std::abs(I_com(kRow[k], kCol[k])) + std::abs(S(kRow[k], kCol[k])));
    }
  }
  const int t = robot.tcp_body;
  if (!spec.has_payload) {
    if (t >= 0) set.centre[t] += payload0;
    return set;
  }
  if (p0.declared() && !(p0.mass_kg >= spec.payload_min_kg && p0.mass_kg <= spec.payload_max_kg))
    throw_input_error("", field,
                      "the declared payload's " + number_text(p0.mass_kg) + " kg is outside payload=" +
                          number_text(spec.payload_min_kg) + ".." + number_text(spec.payload_max_kg) + " kg");
  if (t < 0) return set;
  // The payload: m in [LO, HI], its CoM c in the cube of half-width R around c0 (body axes: it encloses the
  // ball of radius R in any axes), its inertia about the CoM m I0 / m0. Each parameter is a product of
  // independent intervals (m c_x; m (I0xx / m0 + c_y^2 + c_z^2); m (I0xy / m0 - c_x c_y)), whose exact
  // range interval products give; the box of those ranges encloses every such payload.
  const Interval mass{spec.payload_min_kg, spec.payload_max_kg};
  const Eigen::Matrix3d I_unit = p0.declared() ? Eigen::Matrix3d(I0 / p0.mass_kg) : Eigen::Matrix3d::Zero();
  Interval c[3];
  for (int k = 0; k < 3; ++k) c[k] = {c0[k] - spec.com_radius_m, c0[k] + spec.com_radius_m};
  Interval params[10];
  params[0] = mass;
  for (int k = 0; k < 3; ++k) params[1 + k] = mass * c[k];
  for (int k = 0; k < 3; ++k)
    params[4 + k] = mass * (square(c[(k + 1) % 3]) + square(c[(k + 2) % 3]) + I_unit(k, k));
  for (int k = 3; k < 6; ++k) {
    const Interval cc = c[kRow[k]] * c[kCol[k]];
    params[4 + k] = mass * Interval{I_unit(kRow[k], kCol[k]) - cc.hi, I_unit(kRow[k], kCol[k]) - cc.lo};
  }
  for (int k = 0; k < 10; ++k) {
    set.centre[t][k] += params[k].centre();
    set.half_width[t][k] += params[k].radius();
  }
  return set;
}

double robust_torque_limit(double effort_Nm, const RobustSpec& spec) {
  return (1.0 - spec.headroom) * effort_Nm - spec.friction_Nm;
}

}  // namespace knotspan
