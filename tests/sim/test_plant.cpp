// Plants that differ from the model (sim/plant.hpp) and the study over a set of them (sim/plant_study.hpp):
// each plant's MuJoCo model carries exactly the perturbation it names (its inverse dynamics equal RNEA of the
// planner's model changed the same way, with friction and rotor inertia as their closed forms), the nominal
// plant under the model-inertia feedback runs as the plain verification does, and a study is the same for a
// seed whatever its thread count, with margins that bracket the first failure.
#include <gtest/gtest.h>

#include <random>

#include "planner/robot/dynamics.hpp"
#include "planner/robot/payload.hpp"
#include "planner/solve/planner.hpp"
#include "sim/command_stream.hpp"
#include "sim/plant_study.hpp"
#include "sim/verifier.hpp"
#include "inverse_dynamics_gap.hpp"
#include "sim_fixture.hpp"

namespace knotspan {
namespace {

const SimModel& kitchen_sim() {
  static const SimModel sim = SimModel::build(World(test::kitchen().robot, test::kitchen().scene));
  return sim;
}

// Kitchen task 5's time-optimal plan, stretched to `duration_s` (the same path, slower): a motion that
// clears the kitchen, as fast as the planner makes it or gentler.
SplineTrajectory kitchen_motion(double duration_s) {
  static const SplineTrajectory planned = [] {
    const Plan p = plan(test::kitchen_problem(5), PlanOptions{});
    EXPECT_TRUE(p.success) << p.failure_reason;
    return p.trajectory;
  }();
  SplineTrajectory s = planned;
  s.duration = duration_s;
  return s;
}

PlantSample perturbed(int n) {
  PlantSample p = nominal_plant(n);
  p.payload_given = true;
  p.payload_kg = 2.5;
  p.com_offset_m = Eigen::Vector3d(0.03, -0.05, 0.08);
  for (int j = 0; j < n; ++j) p.link_scale[j] = 0.9 + 0.04 * j;
  return p;
}

TEST(Plant, InverseDynamicsEqualRneaOfTheModelChangedTheSameWay) {
  const SimModel& sim = kitchen_sim();
  const int n = sim.dof();
  const PlantSample p = perturbed(n);
  const PlantModel plant = make_plant_model(sim, p);
  RobotModel changed = sim.robot();
  for (int j = 0; j < n; ++j) {
    changed.bodies[j].mass *= p.link_scale[j];
    changed.bodies[j].inertia_com *= p.link_scale[j];
  }
  Payload payload;
  payload.mass_kg = p.payload_kg;
  payload.com_m = p.com_offset_m;
  attach_payload(payload, changed);
  const auto [worst, effect] = test::inverse_dynamics_gap(sim, sim.robot(), 3, 200, plant.get(), &changed);
  EXPECT_LT(worst, 1e-6);  // N m
  EXPECT_GT(effect, 5.0);  // the perturbation is felt
}

TEST(Plant, FrictionAndRotorInertiaAddTheirClosedForms) {
  const SimModel& sim = kitchen_sim();
  const int n = sim.dof();
  PlantSample p = nominal_plant(n);
  p.viscous_nms = 0.7;
  p.armature_kgm2 = 0.05;
  const PlantModel plant = make_plant_model(sim, p);
  mjModel* a = mj_copyModel(nullptr, sim.model());
  mjModel* b = mj_copyModel(nullptr, plant.get());
  a->opt.disableflags |= mjDSBL_CONSTRAINT;
  b->opt.disableflags |= mjDSBL_CONSTRAINT;
  mjData* da = mj_makeData(a);
  mjData* db = mj_makeData(b);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    const JointVector q = test::random_q(sim.robot(), rng);
    JointVector qd(n), qdd(n);
    for (int i = 0; i < n; ++i) {
      qd[i] = 3.0 * unit(rng);
      qdd[i] = 10.0 * unit(rng);
      for (mjData* d : {da, db}) {
        d->qpos[sim.qpos_address(i)] = q[i];
        d->qvel[sim.dof_address(i)] = qd[i];
        d->qacc[sim.dof_address(i)] = qdd[i];
      }
    }
    mj_inverse(a, da);
    mj_inverse(b, db);
    for (int i = 0; i < n; ++i) {
      const int k = sim.dof_address(i);
      const double expected = p.armature_kgm2 * qdd[i] + p.viscous_nms * qd[i];
      worst = std::max(worst, std::abs(db->qfrc_inverse[k] - da->qfrc_inverse[k] - expected));
    }
  }
  EXPECT_LT(worst, 1e-9);
  mj_deleteData(da);
  mj_deleteData(db);
  mj_deleteModel(a);
  mj_deleteModel(b);
}

TEST(Plant, TheNominalPlantRunsAsThePlainVerification) {
  // The plant path feeds back through the planner's M(q) (RNEA), the plain one through MuJoCo's: on the
  // model itself the two are the same matrix, so the runs agree to round-off.
  const SimModel& sim = kitchen_sim();
  const SplineTrajectory traj = kitchen_motion(3.0);
  const VerifyReport plain = verify(sim, traj);
  PlantStudyOptions o;
  const PlantRun nominal = run_on_plant(sim, traj, nominal_plant(sim.dof()), o);
  ASSERT_TRUE(plain.passed);
  EXPECT_TRUE(nominal.passed) << nominal.first.check << " " << nominal.first.subject;
  EXPECT_NEAR(nominal.max_tcp_tracking_error_m, plain.max_tcp_tracking_error, 1e-9);
}

TEST(Plant, EveryControllerFollowsTheNominalPlant) {
  const SimModel& sim = kitchen_sim();
  const SplineTrajectory traj = kitchen_motion(3.0);
  for (ControllerKind k : {ControllerKind::kTorque, ControllerKind::kPosition, ControllerKind::kFranka}) {
    PlantStudyOptions o;
    o.execution.controller = k;
    const PlantRun r = run_on_plant(sim, traj, nominal_plant(sim.dof()), o);
    EXPECT_TRUE(r.passed) << controller_name(k) << ": " << r.first.check << " " << r.first.subject;
    EXPECT_LT(r.max_tcp_tracking_error_m, 1e-3) << controller_name(k);
  }
}

TEST(Plant, IntegralActionRemovesThePayloadsSteadyStateError) {
  // An unmodelled 1.5 kg under PD leaves a constant error while holding the goal; integral action drives it
  // out. The settle phase is long enough for the integrator (corner 1 Hz) to act.
  const SimModel& sim = kitchen_sim();
  const SplineTrajectory traj = kitchen_motion(3.0);
  const PlantSample p = payload_plant(sim.dof(), 1.5);
  PlantStudyOptions pd, pid;
  pd.execution.settle_time = pid.execution.settle_time = 3.0;
  pid.execution.integral_hz = 1.0;
  const PlantModel plant = make_plant_model(sim, p);
  ExecutionOptions e_pd = pd.execution, e_pid = pid.execution;
  e_pd.plant = e_pid.plant = plant.get();
  const ExecutionResult a = execute(sim, traj, e_pd);
  const ExecutionResult b = execute(sim, traj, e_pid);
  EXPECT_GT(a.goal_position_error, 1e-3);
  EXPECT_LT(b.goal_position_error, 0.1 * a.goal_position_error);
}

TEST(Plant, FrankaControllerAbortsAtTheFirstCommandOverItsLimits) {
  // The kitchen motion squeezed into 0.4 s needs far more acceleration than the UR5e's limits: the stream's
  // first offending difference (command_stream.hpp) is where the reflex stops the run.
  const SimModel& sim = kitchen_sim();
  const SplineTrajectory traj = kitchen_motion(0.4);
  double first_t = 1e9;
  for_each_command_difference(traj, 1000.0, [&](const CommandDifference& c) {
    for (int i = 0; i < c.value.size(); ++i) {
      const JointLimits& l = sim.robot().bodies[i].limits;
      const double limit = c.order == 1 ? l.velocity : c.order == 2 ? l.acceleration : l.jerk;
      if (limit > 0.0 && std::abs(c.value[i]) > limit * 1.001) first_t = std::min(first_t, c.t);
    }
  });
  ASSERT_LT(first_t, 0.4);
  PlantStudyOptions o;
  o.execution.controller = ControllerKind::kFranka;
  const PlantRun r = run_on_plant(sim, traj, nominal_plant(sim.dof()), o);
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.first.check, check::kReflex);
  EXPECT_NEAR(r.first.first_time, std::max(0.0, first_t), 1e-3 + 1e-9);
}

TEST(PlantStudy, ARunInReusedDataIsTheRunInFreshData) {
  // A study's threads run plant after plant in one plant model and mjData each: a run must not inherit anything from the
  // one before it (warm starts, integral state, warnings), so its verdict and maxima are exactly a fresh one's.
  const SimModel& sim = kitchen_sim();
  const SplineTrajectory traj = kitchen_motion(2.0);
  PlantStudyOptions o;
  o.execution.integral_hz = 1.0;
  const PlantSample heavy = payload_plant(sim.dof(), 5.0), other = perturbed(sim.dof());
  const PlantRun fresh = run_on_plant(sim, traj, other, o);
  PlantScratch scratch(sim);
  run_on_plant(sim, traj, heavy, o, &scratch);
  const PlantRun reused = run_on_plant(sim, traj, other, o, &scratch);
  EXPECT_EQ(reused.passed, fresh.passed);
  EXPECT_EQ(reused.first.check, fresh.first.check);
  EXPECT_EQ(reused.first.first_time, fresh.first.first_time);
  EXPECT_EQ(reused.max_tcp_tracking_error_m, fresh.max_tcp_tracking_error_m);
  EXPECT_EQ(reused.max_tracking_clearance_ratio, fresh.max_tracking_clearance_ratio);
  EXPECT_EQ(reused.max_torque_ratio, fresh.max_torque_ratio);
  EXPECT_GT(fresh.max_tcp_tracking_error_m, 0.0);
}

TEST(PlantStudy, IsTheSameForASeedWhateverTheThreadCount) {
  const SimModel& sim = kitchen_sim();
  const SplineTrajectory traj = kitchen_motion(3.0);
  PlantStudyOptions o;
  o.set = parse_plant_set("payload=0..2,inertia=0.1,delay=0..2,noise=1e-5", "--plant");
  o.samples = 6;
  o.seed = 11;
  o.margins = false;
  o.threads = 1;
  const PlantStudy one = run_plant_study(sim, traj, o);
  o.threads = 2;
  const PlantStudy two = run_plant_study(sim, traj, o);
  ASSERT_EQ(one.runs, 1 + 8 + 6);  // nominal, 2^3 corners, samples
  ASSERT_EQ(one.runs, two.runs);
  EXPECT_EQ(one.passed, two.passed);
  for (std::size_t i = 0; i < one.samples.size(); ++i) {
    EXPECT_EQ(one.samples[i].plant.payload_kg, two.samples[i].plant.payload_kg);
    EXPECT_EQ(one.samples[i].max_tcp_tracking_error_m, two.samples[i].max_tcp_tracking_error_m);
  }
  // Samples lie in the set; corners at its extremes.
  for (const PlantRun& r : one.samples) {
    EXPECT_GE(r.plant.payload_kg, 0.0);
    EXPECT_LE(r.plant.payload_kg, 2.0);
    EXPECT_GE(r.plant.delay_ms, 0.0);
    EXPECT_LE(r.plant.delay_ms, 2.0);
    for (double s : r.plant.link_scale) EXPECT_NEAR(s, 1.0, 0.1 + 1e-12);
  }
  for (const PlantRun& r : one.corners) {
    EXPECT_TRUE(r.plant.payload_kg == 0.0 || r.plant.payload_kg == 2.0);
    EXPECT_NEAR(std::abs(r.plant.link_scale[0] - 1.0), 0.1, 1e-12);
  }
}

TEST(PlantStudy, ThePayloadMarginPassesAndOneBisectionStepAboveItFails) {
  const SimModel& sim = kitchen_sim();
  const SplineTrajectory traj = kitchen_motion(2.0);
  PlantStudyOptions o;
  o.set = parse_plant_set("payload=0..1", "--plant");
  o.samples = 0;
  o.margin_steps = 4;
  const PlantStudy s = run_plant_study(sim, traj, o);
  ASSERT_TRUE(s.nominal.passed);
  ASSERT_FALSE(s.margin_payload_capped) << "the motion carries " << o.max_payload_kg << " kg";
  auto passes = [&](double kg) {
    return run_on_plant(sim, traj, payload_plant(sim.dof(), kg), o).passed;
  };
  const double step = o.max_payload_kg / std::ldexp(1.0, o.margin_steps + 2);
  EXPECT_TRUE(passes(s.margin_payload_kg));
  EXPECT_FALSE(passes(s.margin_payload_kg + step));
}

}  // namespace
}  // namespace knotspan
