#pragma once
// Another planner's trajectory as samples (t_i, q_i, and optionally qd_i, qdd_i) at any, possibly
// non-uniform, times, interpolated per segment by the quintic Hermite polynomial that matches q, qd and qdd
// at both ends: positions, velocities and accelerations are continuous, and a smooth trajectory sampled at
// 100 Hz is reproduced to ~h^6 q^(6). Missing derivatives are estimated by the second-order finite
// differences of the three nearest samples on their own (non-uniform) spacing: qd from q, and qdd from qd
// (given or estimated).
#include <Eigen/Core>
#include <vector>

#include "planner/spline/joint_trajectory.hpp"

namespace knotspan {

// The most samples a trajectory CSV may hold (docs/cli.md, "Bounds"): one a millisecond over the longest
// trajectory (kMaxTrajectoryDuration_s, spline/trajectory.hpp). Each costs ~200 bytes here and as much
// again while the file is read: ~120 MB at the bound.
inline constexpr int kMaxTrajectorySamples = 300000;

class SampledTrajectory final : public JointTrajectory {
 public:
  // times: at least 2, strictly increasing, finite; shifted so the first sample is at t = 0.
  // q: samples x joints; qd, qdd: empty (estimated) or the same shape. Throws std::invalid_argument.
  SampledTrajectory(std::vector<double> times, Eigen::MatrixXd q, Eigen::MatrixXd qd = {},
                    Eigen::MatrixXd qdd = {});

  int dof() const override { return static_cast<int>(q_.cols()); }
  double duration_s() const override { return t_.back(); }
  void evaluate(double t, double* q, double* qd, double* qdd) const override;

  int samples() const { return static_cast<int>(t_.size()); }
  double time_offset() const { return offset_; }  // the first sample's original time
  bool velocities_given() const { return velocities_given_; }
  bool accelerations_given() const { return accelerations_given_; }

 private:
  std::vector<double> t_;
  Eigen::MatrixXd q_, qd_, qdd_;
  double offset_ = 0.0;
  bool velocities_given_ = false, accelerations_given_ = false;
};

// d/dt of the samples f (rows at times t), by the three-point formula on non-uniform spacing (one-sided at
// the ends; two samples: the secant).
Eigen::MatrixXd finite_difference(const std::vector<double>& t, const Eigen::MatrixXd& f);

}  // namespace knotspan
