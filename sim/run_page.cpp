#include "sim/run_page.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>

#include "planner/robot/kinematics.hpp"
#include "planner/util/number_text.hpp"
#include "planner/util/version.hpp"
#include "planner/world/clearance.hpp"
#include "sim/html_page.hpp"
#include "sim/mjcf_builder.hpp"
#include "sim/page_assets.hpp"

namespace knotspan {
namespace {

using nlohmann::json;

std::string floats(const std::vector<float>& v) {
  return base64(v.data(), v.size() * sizeof(float));
}

std::string text_or_unrecorded(const std::string& s) {
  return s.empty() ? "not recorded" : s;
}

std::string seconds_or_unrecorded(double s) {
  return std::isfinite(s) ? number_text(s, 4) + " s" : "not recorded";
}

// The series' step indices shown as frames, and the steps each frame stands for: those nearer to it than to
// its neighbours, [begin[k], end[k]).
struct Frames {
  std::vector<std::size_t> step, begin, end;
  std::size_t size() const { return step.size(); }
};

std::size_t step_at(const std::vector<VerifySample>& series, double t) {
  const auto it = std::lower_bound(series.begin(), series.end(), t,
                                   [](const VerifySample& s, double time) { return s.t < time; });
  if (it == series.end()) return series.size() - 1;
  const std::size_t i = static_cast<std::size_t>(it - series.begin());
  return i > 0 && t - series[i - 1].t < it->t - t ? i - 1 : i;
}

Frames choose_frames(const VerifyReport& r) {
  const auto& s = r.series;
  const std::size_t n = s.size();
  const double dt = n > 1 ? (s.back().t - s.front().t) / static_cast<double>(n - 1) : 1.0;
  std::size_t stride = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(1.0 / (kPageFrameRateHz * dt))));
  stride = std::max(stride, (n + kMaxPageFrames - 1) / kMaxPageFrames);
  Frames f;
  for (std::size_t i = 0; i < n; i += stride) f.step.push_back(i);
  if (f.step.back() != n - 1) f.step.push_back(n - 1);
  for (const Violation& v : r.violations)
    for (double t : {v.first_time, v.worst_time, v.last_time}) f.step.push_back(step_at(s, t));
  std::sort(f.step.begin(), f.step.end());
  f.step.erase(std::unique(f.step.begin(), f.step.end()), f.step.end());
  for (std::size_t k = 0; k < f.size(); ++k) {
    f.begin.push_back(k == 0 ? 0 : (f.step[k - 1] + f.step[k]) / 2 + 1);
    f.end.push_back(k + 1 == f.size() ? n : (f.step[k] + f.step[k + 1]) / 2 + 1);
  }
  return f;
}

struct Family {
  std::string key, title, unit, note;
  std::vector<std::string> names;
  std::vector<std::vector<float>> values;
  std::vector<double> limits;
  std::string shade;
  json to_json() const {
    json v = json::array();
    for (const auto& s : values) v.push_back(floats(s));
    return {{"key", key},     {"title", title},   {"unit", unit},   {"note", note},
            {"names", names}, {"values", v},      {"limits", limits}, {"shade", shade}};
  }
};

using SampleValue = std::function<double(const VerifySample&, int)>;
using SampleBroken = std::function<bool(const VerifySample&, int)>;

class FamilyBuilder {
 public:
  FamilyBuilder(const VerifyReport& r, const Frames& f, const VerifyOptions& o, int dof)
      : r_(r), f_(f), o_(o), joint_marks_(dof, std::string(f.size(), '0')) {}

  // `broken` is the verifier's rule for series i at one step (Verifier::observe); only judged steps count.
  Family per_step(const std::string& key, const std::string& title, const std::string& unit,
                  const std::vector<std::string>& names, const std::vector<double>& limits,
                  const SampleValue& value, const SampleBroken& broken, bool marks_joints) {
    Family fam{key, title, unit, "", names, {}, limits, std::string(f_.size(), '0')};
    fam.values.assign(names.size(), std::vector<float>(f_.size()));
    for (std::size_t k = 0; k < f_.size(); ++k) {
      for (std::size_t i = 0; i < names.size(); ++i)
        fam.values[i][k] = static_cast<float>(value(r_.series[f_.step[k]], static_cast<int>(i)));
      for (std::size_t step = f_.begin[k]; step < f_.end[k]; ++step) {
        const VerifySample& s = r_.series[step];
        if (!judged(s)) continue;
        for (std::size_t i = 0; i < names.size(); ++i) {
          if (!broken(s, static_cast<int>(i))) continue;
          fam.shade[k] = '1';
          if (marks_joints) joint_marks_[i][k] = '1';
        }
      }
    }
    return fam;
  }

  bool judged(const VerifySample& s) const {
    return o_.check_settle_phase || s.t <= r_.trajectory_duration;
  }
  const std::vector<std::string>& joint_marks() const { return joint_marks_; }

 private:
  const VerifyReport& r_;
  const Frames& f_;
  const VerifyOptions& o_;
  std::vector<std::string> joint_marks_;
};

// The geoms the page draws and the bodies that carry them.
struct Geometry {
  json geoms = json::array(), meshes = json::array();
  std::vector<int> bodies;          // MuJoCo body ids, in the page's body order
  std::vector<int> page_geom;       // MuJoCo geom id -> index in geoms, -1 when not drawn
  std::vector<std::string> notes;
};

const char* geom_type_name(int type) {
  switch (type) {
    case mjGEOM_SPHERE: return "sphere";
    case mjGEOM_CAPSULE: return "capsule";
    case mjGEOM_ELLIPSOID: return "ellipsoid";
    case mjGEOM_CYLINDER: return "cylinder";
    case mjGEOM_BOX: return "box";
    case mjGEOM_MESH: return "mesh";
    default: return nullptr;  // planes and height fields: the floor only
  }
}

// The planner joint that moves MuJoCo body `body` (its own or its nearest ancestor's), -1 for none.
int joint_of_body(const SimModel& sim, int body) {
  const mjModel* m = sim.model();
  for (int b = body; b > 0; b = m->body_parentid[b])
    for (int j = 0; j < sim.dof(); ++j) {
      const int jnt = mj_name2id(m, mjOBJ_JOINT, sim.robot().bodies[j].joint_name.c_str());
      if (jnt >= 0 && m->jnt_bodyid[jnt] == b) return j;
    }
  return -1;
}

Geometry collect_geometry(const SimModel& sim, const mjData* d) {
  const mjModel* m = sim.model();
  Geometry out;
  out.page_geom.assign(m->ngeom, -1);
  std::vector<int> page_body(m->nbody, -1);
  long triangles = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    const char* kind = sim.is_scene_geom(g)                   ? "scene"
                       : sim.is_robot_geom(g)                 ? "robot_shape"
                       : m->geom_group[g] == kRobotVisualGroup ? "robot_visual"
                                                              : nullptr;
    const char* type = geom_type_name(m->geom_type[g]);
    if (!kind || !type) continue;
    json geom = {{"name", sim.geom_name(g)}, {"kind", kind}, {"type", type},
                 {"size", {m->geom_size[3 * g], m->geom_size[3 * g + 1], m->geom_size[3 * g + 2]}}};
    if (m->geom_type[g] == mjGEOM_MESH) {
      const int id = m->geom_dataid[g];
      const int faces = m->mesh_facenum[id];
      if (triangles + faces > kMaxPageMeshTriangles) {
        out.notes.push_back("mesh " + sim.geom_name(g) + " not drawn: the page's meshes are capped at " +
                            std::to_string(kMaxPageMeshTriangles) + " triangles");
        continue;
      }
      triangles += faces;
      const float* v = m->mesh_vert + 3 * m->mesh_vertadr[id];
      const int* f = m->mesh_face + 3 * m->mesh_faceadr[id];
      geom["mesh"] = out.meshes.size();
      out.meshes.push_back({{"vertices", base64(v, sizeof(float) * 3 * m->mesh_vertnum[id])},
                            {"faces", base64(f, sizeof(int) * 3 * faces)}});
    }
    const int body = m->geom_bodyid[g];
    if (body == 0) {  // the world's: placed once, where MuJoCo put it
      mjtNum quat[4];
      mju_mat2Quat(quat, d->geom_xmat + 9 * g);
      geom["body"] = -1;
      geom["pos"] = {d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]};
      geom["quat"] = {quat[0], quat[1], quat[2], quat[3]};
      geom["joint"] = -1;
    } else {
      if (page_body[body] < 0) {
        page_body[body] = static_cast<int>(out.bodies.size());
        out.bodies.push_back(body);
      }
      geom["body"] = page_body[body];
      geom["pos"] = {m->geom_pos[3 * g], m->geom_pos[3 * g + 1], m->geom_pos[3 * g + 2]};
      geom["quat"] = {m->geom_quat[4 * g], m->geom_quat[4 * g + 1], m->geom_quat[4 * g + 2],
                      m->geom_quat[4 * g + 3]};
      geom["joint"] = joint_of_body(sim, body);
    }
    const float* rgba = m->geom_rgba + 4 * g;
    geom["rgba"] = {rgba[0], rgba[1], rgba[2], rgba[3]};
    out.page_geom[g] = static_cast<int>(out.geoms.size());
    out.geoms.push_back(std::move(geom));
  }
  return out;
}

void set_joint_angles(const SimModel& sim, mjData* d, const JointVector& q) {
  for (int j = 0; j < sim.dof(); ++j) d->qpos[sim.qpos_address(j)] = q[j];
  mj_fwdPosition(sim.model(), d);  // kinematics and collision detection at q
}

std::string first_violation_text(const Violation& v) {
  std::string s = "first: " + v.check + " " + v.subject + " at t = " + number_text(v.first_time, 4) +
                  " s (worst " + number_text(v.worst_value, 4);
  if (std::isfinite(v.ratio)) s += ", " + ratio_text(v.ratio) + "x its limit";
  return s + ")";
}

std::string header_html(const SimModel& sim, const VerifyReport& r, const RunFacts& facts) {
  std::string h = "<h1>knotspan report: " + html_escape(facts.title.empty() ? "verified run" : facts.title) +
                  "</h1>\n";
  if (r.passed) {
    h += "<div class=\"verdict passed\" id=\"verdict\">PASSED in MuJoCo\n<span class=\"first\">no violated check "
         "(limit tolerance " + number_text(r.limit_tolerance) + ")</span></div>\n";
  } else {
    h += "<div class=\"verdict failed\" id=\"verdict\">FAILED in MuJoCo: " + std::to_string(r.violations.size()) +
         " violated check(s)";
    if (!r.violations.empty())
      h += "\n<span class=\"first\">" + html_escape(first_violation_text(r.violations.front())) + "</span>";
    h += "</div>\n";
  }
  auto fact = [&](const std::string& name, const std::string& value, bool wide = false) {
    h += std::string("<div class=\"fact") + (wide ? " wide" : "") + "\"><span class=\"name\">" + html_escape(name) +
         "</span><span class=\"value\">" + html_escape(value) + "</span></div>\n";
  };
  h += "<div class=\"facts\" id=\"facts\">\n";
  fact("robot", text_or_unrecorded(facts.robot), true);
  fact("scene", text_or_unrecorded(facts.scene), true);
  fact("payload", facts.payload);
  fact("method", text_or_unrecorded(facts.method));
  fact("solver", text_or_unrecorded(facts.solver));
  fact("status", text_or_unrecorded(facts.status));
  fact("T (duration)", seconds_or_unrecorded(facts.duration_s));
  fact("compute", seconds_or_unrecorded(facts.compute_s));
  fact("physics", number_text(1e-3 / sim.timestep(), 4) + " kHz, " + std::to_string(r.execution.steps) +
                      " steps, goal held " + number_text(r.execution.sim_time - r.trajectory_duration, 3) +
                      " s, goal " + (r.execution.goal_reached ? "reached" : "not reached"),
       true);
  fact("knotspan", version());
  if (!r.trajectory.path.empty()) fact("trajectory", r.trajectory.path + " (hash " + r.trajectory.hash + ")", true);
  for (const std::string& n : facts.notes) fact("note", n, true);
  for (const std::string& n : r.notes) fact("note", n, true);
  h += "</div>\n";
  if (!r.violations.empty()) {
    h += "<h2>Violated checks</h2>\n<table class=\"grid\" id=\"violations\"><tr><th>check</th><th>subject</th>"
         "<th>first [s]</th><th>last [s]</th><th>worst at [s]</th><th>worst</th><th>limit</th><th>ratio</th>"
         "<th>steps</th></tr>\n";
    for (const Violation& v : r.violations) {
      h += "<tr><td>" + html_escape(v.check) + "</td><td>" + html_escape(v.subject) + "</td>";
      for (double x : {v.first_time, v.last_time, v.worst_time, v.worst_value, v.limit})
        h += "<td class=\"num\">" + number_text(x, 5) + "</td>";
      h += "<td class=\"num\">" + (std::isfinite(v.ratio) ? ratio_text(v.ratio) : std::string("-")) + "</td>";
      h += "<td class=\"num\">" + std::to_string(v.steps) + "</td></tr>\n";
    }
    h += "</table>\n";
  }
  return h;
}

}  // namespace

std::string run_page_text(const SimModel& sim, const VerifyReport& r, const VerifyOptions& o,
                          const RunFacts& facts) {
  const std::string title = "knotspan: " + (facts.title.empty() ? std::string("verified run") : facts.title) +
                            (r.passed ? " PASSED" : " FAILED");
  const std::string header = header_html(sim, r, facts);
  if (r.series.empty())
    return html_page_text(title, header + "<p class=\"note\">The verifier kept no series: no replay, no plots.</p>",
                          "null", run_page_assets());
  const RobotModel& robot = sim.robot();
  const int dof = sim.dof();
  const Frames frames = choose_frames(r);
  const std::size_t n = frames.size();
  SimData data(sim);
  mjData* d = data.get();
  set_joint_angles(sim, d, r.series.front().q);
  Geometry geometry = collect_geometry(sim, d);

  // Per frame: body poses, contacts, TCP points, clearances.
  std::vector<float> poses, tcp_planned, tcp_executed, scene_clearance(n), self_clearance(n);
  poses.reserve(n * geometry.bodies.size() * 7);
  json contacts = json::array();
  FrameState fs;
  const bool has_self_pairs = !robot.self_pairs.empty();
  for (std::size_t k = 0; k < n; ++k) {
    const VerifySample& s = r.series[frames.step[k]];
    set_joint_angles(sim, d, s.q);
    for (int b : geometry.bodies) {
      for (int i = 0; i < 3; ++i) poses.push_back(static_cast<float>(d->xpos[3 * b + i]));
      for (int i = 0; i < 4; ++i) poses.push_back(static_cast<float>(d->xquat[4 * b + i]));
    }
    for (int i = 0; i < 3; ++i) tcp_executed.push_back(static_cast<float>(d->site_xpos[3 * sim.tcp_site() + i]));
    std::vector<int> order(d->ncon);
    for (int c = 0; c < d->ncon; ++c) order[c] = c;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return d->contact[a].dist < d->contact[b].dist; });
    if (order.size() > static_cast<std::size_t>(kMaxPageContacts)) order.resize(kMaxPageContacts);
    for (int c : order) {
      const mjContact& con = d->contact[c];
      contacts.push_back({{"k", k},
                          {"p", {con.pos[0], con.pos[1], con.pos[2]}},
                          {"d", con.dist},
                          {"g", {geometry.page_geom[con.geom1], geometry.page_geom[con.geom2]}},
                          {"names", sim.geom_name(con.geom1) + " vs " + sim.geom_name(con.geom2)}});
    }
    forward_kinematics(robot, s.q_des.data(), fs);
    const Eigen::Vector3d tcp = tcp_position(robot, fs);
    for (int i = 0; i < 3; ++i) tcp_planned.push_back(static_cast<float>(tcp[i]));
    const ClearanceReport c = clearance(robot, sim.scene(), s.q.data());
    scene_clearance[k] = static_cast<float>(c.min_external);
    self_clearance[k] = static_cast<float>(c.self.distance);
  }

  // The families, each with the verifier's rule (Verifier::observe) for its shading.
  FamilyBuilder fb(r, frames, o, dof);
  const double tol = 1.0 + o.limit_tolerance;
  std::vector<std::string> joints;
  for (const JointSummary& j : r.joints) joints.push_back(j.joint);
  std::vector<Family> families;
  {
    std::vector<std::string> bounded;
    std::vector<int> index;
    std::string unbounded;
    for (int i = 0; i < dof; ++i) {
      const JointSummary& j = r.joints[i];
      if (std::isfinite(j.lower) && std::isfinite(j.upper)) {
        bounded.push_back(j.joint);
        index.push_back(i);
      } else {
        unbounded += (unbounded.empty() ? "" : ", ") + j.joint;
      }
    }
    auto normalised = [&](const VerifySample& s, int i) {
      const JointSummary& j = r.joints[index[i]];
      const double mid = 0.5 * (j.lower + j.upper);
      return (s.q[index[i]] - mid) / (0.5 * (j.upper - j.lower));
    };
    Family f = fb.per_step(
        check::kPosition, "joint position, (q - mid) / half range", "", bounded, {-1.0, 1.0}, normalised,
        [&](const VerifySample& s, int i) { return std::abs(normalised(s, i)) > tol; }, false);
    if (!unbounded.empty()) f.note = "no position limit: " + unbounded;
    families.push_back(std::move(f));
  }
  struct Ratio {
    const char* key;
    const char* title;
    JointVector VerifySample::*member;
    double JointSummary::*limit;
  };
  for (const Ratio& q : {Ratio{check::kVelocity, "joint velocity / limit", &VerifySample::qd, &JointSummary::velocity_limit},
                         Ratio{check::kAcceleration, "joint acceleration / limit", &VerifySample::qdd,
                               &JointSummary::acceleration_limit},
                         Ratio{check::kTorque, "commanded torque / effort limit", &VerifySample::tau_cmd,
                               &JointSummary::effort_limit},
                         Ratio{check::kAppliedTorque, "applied torque / effort limit", &VerifySample::tau_applied,
                               &JointSummary::effort_limit}}) {
    auto ratio = [&, q](const VerifySample& s, int i) { return (s.*q.member)[i] / r.joints[i].*q.limit; };
    families.push_back(fb.per_step(q.key, q.title, "", joints, {-1.0, 1.0}, ratio,
                                   [&, ratio](const VerifySample& s, int i) { return std::abs(ratio(s, i)) > tol; },
                                   true));
  }
  // Jerk and torque rate where the robot has such limits (side file), judged as the verifier does: the
  // simulated jerk against simulated_jerk_factor x the limit, the feed-forward torque rate against its limit.
  std::vector<std::string> jerk_joints, rate_joints;
  std::vector<int> jerk_index, rate_index;
  for (int i = 0; i < dof; ++i) {
    if (r.joints[i].jerk_limit > 0.0) {
      jerk_joints.push_back(r.joints[i].joint);
      jerk_index.push_back(i);
    }
    if (r.joints[i].torque_rate_limit > 0.0) {
      rate_joints.push_back(r.joints[i].joint);
      rate_index.push_back(i);
    }
  }
  if (!jerk_index.empty()) {
    auto ratio = [&](const VerifySample& s, int i) {
      const int j = jerk_index[i];
      return s.jerk[j] / (o.simulated_jerk_factor * r.joints[j].jerk_limit);
    };
    families.push_back(fb.per_step(
        check::kJerk, "simulated joint jerk / (jerk limit x simulated_jerk_factor)", "", jerk_joints,
        {-1.0, 1.0}, ratio, [&, ratio](const VerifySample& s, int i) { return std::abs(ratio(s, i)) > tol; },
        jerk_index.size() == static_cast<std::size_t>(dof)));
  }
  if (!rate_index.empty()) {
    auto ratio = [&](const VerifySample& s, int i) {
      const int j = rate_index[i];
      return s.torque_rate[j] / r.joints[j].torque_rate_limit;
    };
    families.push_back(fb.per_step(
        check::kTorqueRate, "feed-forward torque rate / limit", "", rate_joints, {-1.0, 1.0}, ratio,
        [&, ratio](const VerifySample& s, int i) { return std::abs(ratio(s, i)) > tol; },
        rate_index.size() == static_cast<std::size_t>(dof)));
  }
  families.push_back(fb.per_step(
      check::kTcpSpeed, "TCP speed (MuJoCo's tcp site)", "m/s", {"tcp"}, {r.tcp_speed_limit},
      [](const VerifySample& s, int) { return s.tcp_speed; },
      [&](const VerifySample& s, int) { return s.tcp_speed / r.tcp_speed_limit > tol; }, false));
  // Clearances come from the frames themselves; a bin is shaded where MuJoCo saw a penetrating contact of
  // the family's kind in it (a violation's span, confirmed by the step's contact distance).
  auto contact_family = [&](const char* key, const char* title, const std::vector<float>& values,
                            const char* violation_check) {
    Family f{key, title, "m", "", {key}, {values}, {0.0}, std::string(n, '0')};
    for (std::size_t k = 0; k < n; ++k) {
      if (values[k] < -o.penetration_tolerance) f.shade[k] = '1';
      for (const Violation& v : r.violations) {
        if (v.check != violation_check) continue;
        for (std::size_t step = frames.begin[k]; step < frames.end[k]; ++step) {
          const VerifySample& s = r.series[step];
          if (s.t >= v.first_time && s.t <= v.last_time && s.min_contact_distance < -o.penetration_tolerance &&
              fb.judged(s))
            f.shade[k] = '1';
        }
      }
    }
    return f;
  };
  if (sim.scene().obstacles.empty())
    families.back().note = "clearance to the scene: the scene has no obstacles";
  else
    families.push_back(contact_family("scene_clearance", "clearance to the scene (planner's shapes, at the frames)",
                                    scene_clearance, check::kCollision));
  if (has_self_pairs)
    families.push_back(contact_family("self_clearance", "self clearance, SRDF pairs (planner's shapes, at the frames)",
                                      self_clearance, check::kSelfCollision));
  else
    families.back().note = "self clearance: the robot has no self-collision pairs";
  families.push_back(fb.per_step(
      check::kJointTracking, "joint tracking error |q_des - q|", "rad", joints, {o.max_joint_tracking_error},
      [](const VerifySample& s, int i) { return std::abs(s.q_des[i] - s.q[i]); },
      [&](const VerifySample& s, int i) { return std::abs(s.q_des[i] - s.q[i]) > o.max_joint_tracking_error; },
      true));
  families.push_back(fb.per_step(
      check::kTcpTracking, "TCP tracking error (planner FK of q_des vs MuJoCo's tcp site)", "m", {"tcp"},
      {o.max_tcp_tracking_error}, [](const VerifySample& s, int) { return s.tcp_tracking_error; },
      [&](const VerifySample& s, int) { return s.tcp_tracking_error > o.max_tcp_tracking_error; }, false));
  families.push_back(fb.per_step(
      check::kTorqueModel, "|applied torque - planned torque|", "N m", joints, {o.max_torque_model_error},
      [](const VerifySample& s, int i) { return std::abs(s.tau_applied[i] - s.tau_ff[i]); },
      [&](const VerifySample& s, int i) { return std::abs(s.tau_applied[i] - s.tau_ff[i]) > o.max_torque_model_error; },
      true));

  std::vector<float> t(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = static_cast<float>(r.series[frames.step[k]].t);
  json page;
  page["format"] = "knotspan report page 1";
  page["t"] = floats(t);
  page["frame_rate_hz"] = kPageFrameRateHz;
  page["trajectory_duration_s"] = r.trajectory_duration;
  page["families"] = json::array();
  for (const Family& f : families) page["families"].push_back(f.to_json());
  page["joint_violated"] = fb.joint_marks();
  page["violations"] = json::array();
  for (const Violation& v : r.violations)
    page["violations"].push_back({{"check", v.check}, {"subject", v.subject}, {"first_time", v.first_time},
                                  {"last_time", v.last_time}, {"worst_time", v.worst_time}});
  page["geoms"] = std::move(geometry.geoms);
  page["meshes"] = std::move(geometry.meshes);
  page["bodies"] = geometry.bodies.size();
  page["poses"] = floats(poses);
  page["tcp_planned"] = floats(tcp_planned);
  page["tcp_executed"] = floats(tcp_executed);
  page["contacts"] = std::move(contacts);
  // The video's camera, so that the replay starts from the same view.
  const int cam = mj_name2id(sim.model(), mjOBJ_CAMERA, kOverviewCamera);
  if (cam >= 0) {
    set_joint_angles(sim, d, r.series.front().q);
    const mjtNum* x = d->cam_xpos + 3 * cam;
    const mjtNum* R = d->cam_xmat + 9 * cam;  // row-major; MuJoCo's cameras look along -z, y up
    page["camera"] = {{"pos", {x[0], x[1], x[2]}},
                      {"forward", {-R[2], -R[5], -R[8]}},
                      {"up", {R[1], R[4], R[7]}},
                      {"fovy", sim.model()->cam_fovy[cam]}};
  }
  std::string replay_note =
      "Frames every " + number_text(1.0 / kPageFrameRateHz, 3) + " s of the executed motion (at most " +
      std::to_string(kMaxPageFrames) + ", and the first, last and worst step of every violation): " +
      std::to_string(n) + " frames. Orange: the robot's collision shapes; grey: its URDF geoms and the " +
      "obstacles as MuJoCo simulated them; orange line: the planned TCP path; blue dot: the executed TCP; red " +
      "dots: penetrating contacts, yellow: contacts within MuJoCo's margin; red links: a joint limit broken " +
      "in the frame. Drag to orbit, scroll to zoom.";
  for (const std::string& note : geometry.notes) replay_note += " " + note + ".";
  page["replay_note"] = replay_note;
  page["plot_note"] =
      "Each value is the one at the frame's step; a bin is shaded red where any physics step in it broke the "
      "verifier's rule for that family (limit tolerance " + number_text(o.limit_tolerance) +
      "), so a violation between frames still shows. Dashed red: the limits. Click a chart to move the replay. "
      "No jerk chart: knotspan declares no jerk limit.";
  return html_page_text(title, header, page.dump(), run_page_assets());
}

}  // namespace knotspan
