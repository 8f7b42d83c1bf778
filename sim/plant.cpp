#include "sim/plant.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "planner/util/number_text.hpp"

namespace knotspan {
namespace {

// A body's mass properties in its own frame: what MuJoCo stores as (mass, ipos, iquat, inertia).
struct MassProperties {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about com, body axes
};

MassProperties body_mass_properties(const mjModel* m, int b) {
  MassProperties p;
  p.mass = m->body_mass[b];
  p.com = Eigen::Vector3d(m->body_ipos[3 * b], m->body_ipos[3 * b + 1], m->body_ipos[3 * b + 2]);
  const mjtNum* q = m->body_iquat + 4 * b;
  const Eigen::Matrix3d R = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  const Eigen::Vector3d d(m->body_inertia[3 * b], m->body_inertia[3 * b + 1], m->body_inertia[3 * b + 2]);
  p.inertia = R * d.asDiagonal() * R.transpose();
  return p;
}

// The inertia a point mass `mass` at offset r adds about the origin (parallel axis theorem).
Eigen::Matrix3d parallel_axis(double mass, const Eigen::Vector3d& r) {
  return mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
}

MassProperties lumped(const MassProperties& a, const MassProperties& b) {
  MassProperties s;
  s.mass = a.mass + b.mass;
  if (!(s.mass > 0.0)) return s;
  s.com = (a.mass * a.com + b.mass * b.com) / s.mass;
  s.inertia = a.inertia + parallel_axis(a.mass, a.com - s.com) + b.inertia + parallel_axis(b.mass, b.com - s.com);
  return s;
}

// Back into MuJoCo's principal form; a right-handed frame so that the quaternion is a rotation.
void set_body_mass_properties(mjModel* m, int b, const MassProperties& p) {
  m->body_mass[b] = p.mass;
  for (int k = 0; k < 3; ++k) m->body_ipos[3 * b + k] = p.com[k];
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (p.inertia + p.inertia.transpose()));
  Eigen::Matrix3d R = eig.eigenvectors();
  if (R.determinant() < 0.0) R.col(2) = -R.col(2);
  const Eigen::Quaterniond q(R);
  m->body_iquat[4 * b] = q.w();
  m->body_iquat[4 * b + 1] = q.x();
  m->body_iquat[4 * b + 2] = q.y();
  m->body_iquat[4 * b + 3] = q.z();
  for (int k = 0; k < 3; ++k) m->body_inertia[3 * b + k] = std::max(0.0, eig.eigenvalues()[k]);
}

int body_of_joint(const SimModel& sim, int joint) {
  const mjModel* m = sim.model();
  return m->jnt_bodyid[m->dof_jntid[sim.dof_address(joint)]];
}

double uniform(std::mt19937_64& rng, const Interval& v) {
  return v.lo + (v.hi - v.lo) * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
}

PlantSample fixed_part(const PlantSet& set, int joints) {
  PlantSample p = nominal_plant(joints);
  p.payload_given = set.payload_given;
  p.payload_kg = set.payload_kg.lo;
  p.viscous_nms = set.viscous_nms.lo;
  p.coulomb_nm = set.coulomb_nm.lo;
  p.armature_kgm2 = set.armature_kgm2.lo;
  p.delay_ms = set.delay_ms.lo;
  p.noise_rad = set.noise_rad;
  return p;
}

}  // namespace

PlantSample nominal_plant(int joints) {
  PlantSample p;
  p.label = "nominal";
  p.link_scale.assign(joints, 1.0);
  return p;
}

PlantSample payload_plant(int joints, double payload_kg) {
  PlantSample p = nominal_plant(joints);
  p.payload_given = true;
  p.payload_kg = payload_kg;
  p.label = "payload " + number_text(payload_kg, 4) + " kg";
  return p;
}

std::vector<PlantSample> plant_corners(const PlantSet& set, int joints, std::uint64_t seed) {
  const std::vector<std::string> axes = varying_axes(set);
  std::vector<PlantSample> corners;
  for (unsigned bits = 0; bits < (1u << axes.size()); ++bits) {
    PlantSample p = fixed_part(set, joints);
    for (std::size_t a = 0; a < axes.size(); ++a) {
      const bool high = bits & (1u << a);
      const std::string& axis = axes[a];
      const double sign = high ? 1.0 : -1.0;
      if (axis == "payload") p.payload_kg = high ? set.payload_kg.hi : set.payload_kg.lo;
      if (axis == "com_x") p.com_offset_m.x() = sign * set.com_m;
      if (axis == "com_y") p.com_offset_m.y() = sign * set.com_m;
      if (axis == "com_z") p.com_offset_m.z() = sign * set.com_m;
      if (axis == "inertia") p.link_scale.assign(joints, 1.0 + sign * set.inertia);
      if (axis == "viscous") p.viscous_nms = high ? set.viscous_nms.hi : set.viscous_nms.lo;
      if (axis == "coulomb") p.coulomb_nm = high ? set.coulomb_nm.hi : set.coulomb_nm.lo;
      if (axis == "armature") p.armature_kgm2 = high ? set.armature_kgm2.hi : set.armature_kgm2.lo;
      if (axis == "delay") p.delay_ms = high ? set.delay_ms.hi : set.delay_ms.lo;
    }
    p.label = "corner " + std::to_string(bits);
    // Corners and samples draw their noise from disjoint streams: corners count down from the top.
    p.noise_seed = seed ^ (0xC0FFEEull << 32) ^ bits;
    corners.push_back(std::move(p));
  }
  return corners;
}

PlantSample plant_sample(const PlantSet& set, int joints, std::uint64_t seed, int index) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(index), 0x9e3779b9u};
  std::mt19937_64 rng(seq);
  PlantSample p = fixed_part(set, joints);
  p.label = "sample " + std::to_string(index);
  p.payload_kg = uniform(rng, set.payload_kg);
  for (int k = 0; k < 3; ++k) p.com_offset_m[k] = uniform(rng, {-set.com_m, set.com_m});
  for (int j = 0; j < joints; ++j) p.link_scale[j] = 1.0 + uniform(rng, {-set.inertia, set.inertia});
  p.viscous_nms = uniform(rng, set.viscous_nms);
  p.coulomb_nm = uniform(rng, set.coulomb_nm);
  p.armature_kgm2 = uniform(rng, set.armature_kgm2);
  p.delay_ms = uniform(rng, set.delay_ms);
  p.noise_seed = rng();
  return p;
}

std::string plant_sample_text(const PlantSample& p) {
  std::string t = p.payload_given ? "payload " + number_text(p.payload_kg, 4) + " kg" : "declared payload";
  if (p.com_offset_m.squaredNorm() > 0.0)
    t += " at +[" + number_text(p.com_offset_m.x(), 3) + ", " + number_text(p.com_offset_m.y(), 3) + ", " +
         number_text(p.com_offset_m.z(), 3) + "] m";
  double lo = 1.0, hi = 1.0;
  for (double s : p.link_scale) lo = std::min(lo, s), hi = std::max(hi, s);
  if (lo != 1.0 || hi != 1.0) t += ", links x[" + number_text(lo, 4) + ".." + number_text(hi, 4) + "]";
  if (p.viscous_nms > 0.0) t += ", viscous " + number_text(p.viscous_nms, 4) + " N m s/rad";
  if (p.coulomb_nm > 0.0) t += ", coulomb " + number_text(p.coulomb_nm, 4) + " N m";
  if (p.armature_kgm2 > 0.0) t += ", armature " + number_text(p.armature_kgm2, 4) + " kg m^2";
  if (p.delay_ms > 0.0) t += ", delay " + number_text(p.delay_ms, 4) + " ms";
  if (p.noise_rad > 0.0) t += ", noise " + number_text(p.noise_rad, 3) + " rad";
  return t;
}

namespace {

// The plant's changes to a copy of the nominal model, then its derived constants.
void perturb(mjModel* m, const SimModel& nominal, const PlantSample& plant, mjData* scratch) {
  const RobotModel& robot = nominal.robot();
  for (int j = 0; j < robot.dof(); ++j) {
    const int b = body_of_joint(nominal, j);
    const double s = j < static_cast<int>(plant.link_scale.size()) ? plant.link_scale[j] : 1.0;
    m->body_mass[b] *= s;
    for (int k = 0; k < 3; ++k) m->body_inertia[3 * b + k] *= s;
    const int dof = nominal.dof_address(j);
    m->dof_damping[dof] = plant.viscous_nms;
    m->dof_frictionloss[dof] = plant.coulomb_nm;
    m->dof_armature[dof] += plant.armature_kgm2;
  }
  if (plant.payload_given) {
    const int tcp_body = mj_name2id(m, mjOBJ_BODY, robot.links[robot.tcp_link].name.c_str());
    if (tcp_body < 0) throw SimError("plant: the TCP link '" + robot.links[robot.tcp_link].name + "' has no body");
    // The declared payload's body (if any) is emptied: the plant carries this payload instead.
    const int declared = mj_name2id(m, mjOBJ_BODY, kPayloadBody);
    if (declared >= 0) {
      m->body_mass[declared] = 0.0;
      for (int k = 0; k < 3; ++k) m->body_inertia[3 * declared + k] = 0.0;
    }
    MassProperties payload;
    payload.mass = plant.payload_kg;
    payload.com = robot.tcp_point + robot.payload.com_m + plant.com_offset_m;
    payload.inertia = robot.payload.inertia_kgm2;
    set_body_mass_properties(m, tcp_body, lumped(body_mass_properties(m, tcp_body), payload));
  }
  if (scratch) {
    mj_setConst(m, scratch);
  } else {
    SimData data_for_constants(nominal);
    mj_setConst(m, data_for_constants.get());
  }
}

}  // namespace

PlantModel make_plant_model(const SimModel& nominal, const PlantSample& plant, mjData* scratch) {
  PlantModel m(mj_copyModel(nullptr, nominal.model()));
  if (!m) throw SimError("MuJoCo could not copy the model for a plant");
  perturb(m.get(), nominal, plant, scratch);
  return m;
}

void set_plant_model(mjModel* into, const SimModel& nominal, const PlantSample& plant, mjData* scratch) {
  mj_copyModel(into, nominal.model());  // same structure: into's buffers are reused, nothing is allocated
  perturb(into, nominal, plant, scratch);
}

}  // namespace knotspan
