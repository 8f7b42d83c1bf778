#include "planner/robot/payload.hpp"

#include <cmath>
#include <sstream>

#include "planner/robot/body_lumping.hpp"
#include "planner/robot/rigid_inertia.hpp"
#include "planner/robot/robot_model.hpp"
#include "planner/util/errors.hpp"
#include "planner/util/number_text.hpp"
#include "planner/util/yaml_reader.hpp"

namespace knotspan {

namespace {

// A centre of mass further than this from the TCP is a slip of units (mm for m), not a payload.
constexpr double kMaxPayloadReach_m = 10.0;

std::string vector_text(const Eigen::Vector3d& v) {
  return "[" + number_text(v.x()) + ", " + number_text(v.y()) + ", " + number_text(v.z()) + "]";
}

}  // namespace

Payload payload_from_values(const std::vector<double>& v, const std::string& file, const std::string& field) {
  if (v.size() != 1 && v.size() != 4 && v.size() != 10)
    throw_input_error(file, field,
                      "expected MASS[,CX,CY,CZ[,IXX,IYY,IZZ,IXY,IXZ,IYZ]] (1, 4 or 10 numbers; kg, m in the TCP "
                      "frame, kg m^2), got " +
                          std::to_string(v.size()));
  Payload p;
  p.mass_kg = v[0];
  if (v.size() >= 4) p.com_m = Eigen::Vector3d(v[1], v[2], v[3]);
  if (v.size() == 10) p.inertia_kgm2 << v[4], v[7], v[8], v[7], v[5], v[9], v[8], v[9], v[6];
  check_payload(p, file, field);
  return p;
}

Payload parse_payload(const std::string& text, const std::string& field) {
  std::vector<double> values;
  std::stringstream ss(text);
  for (std::string cell; std::getline(ss, cell, ',');) {
    char* end = nullptr;
    const double x = std::strtod(cell.c_str(), &end);
    if (cell.empty() || end != cell.c_str() + cell.size() || !std::isfinite(x))
      throw_input_error("", field, "'" + cell + "' in '" + text + "' is not a finite number");
    values.push_back(x);
  }
  if (!text.empty() && text.back() == ',') throw_input_error("", field, "'" + text + "' ends in a comma");
  return payload_from_values(values, "", field);
}

Payload read_payload(const YamlField& f) {
  Payload p;
  p.mass_kg = f["mass"].as_number();
  if (f.has("center_of_mass")) p.com_m = f["center_of_mass"].as_vec3();
  if (f.has("inertia")) p.inertia_kgm2 = read_rigid_inertia(f["inertia"]);
  check_payload(p, f.file(), f.path());
  return p;
}

void check_payload(const Payload& p, const std::string& file, const std::string& field) {
  std::string problem = mass_problem(p.mass_kg);
  if (problem.empty() && !(p.com_m.allFinite() && p.com_m.norm() <= kMaxPayloadReach_m))
    problem = "centre of mass " + vector_text(p.com_m) + " m is more than " + number_text(kMaxPayloadReach_m) +
              " m from the TCP (or not finite)";
  if (problem.empty()) problem = rigid_inertia_problem(p.inertia_kgm2);
  if (problem.empty() && p.mass_kg == 0.0 && (!p.com_m.isZero() || !p.inertia_kgm2.isZero()))
    problem = "a centre of mass or inertia without a mass";
  if (!problem.empty()) throw_input_error(file, field, problem);
}

std::string payload_text(const Payload& p) {
  if (!p.declared()) return "none declared";
  std::string s = number_text(p.mass_kg) + " kg at " + vector_text(p.com_m) + " m (TCP frame)";
  if (!p.inertia_kgm2.isZero())
    s += ", inertia diag " + vector_text(p.inertia_kgm2.diagonal()) + " kg m^2";
  return s;
}

std::vector<double> payload_values(const Payload& p) {
  const Eigen::Matrix3d& I = p.inertia_kgm2;
  return {p.mass_kg, p.com_m.x(), p.com_m.y(), p.com_m.z(), I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)};
}

void attach_payload(const Payload& p, RobotModel& model) {
  if (model.payload.declared()) throw_input_error("", "payload", "the robot already carries a payload");
  if (!p.declared()) return;
  // The TCP frame in the body: the TCP link's axes at the TCP point.
  const Eigen::Matrix3d R = model.links[model.tcp_link].in_body.linear();
  lump_into(model.bodies[model.tcp_body], p.mass_kg, model.tcp_in_body + R * p.com_m,
            R * p.inertia_kgm2 * R.transpose());
  model.payload = p;
}

}  // namespace knotspan
