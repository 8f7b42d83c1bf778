#pragma once
// What the executor, verifier and renderer need from a trajectory, whoever planned it: its joint count,
// its duration and the desired state at any time. Implemented by knotspan's SplineTrajectory and by
// SampledTrajectory (another planner's samples, interpolated).
namespace knotspan {

class JointTrajectory {
 public:
  virtual ~JointTrajectory() = default;
  virtual int dof() const = 0;
  virtual double duration_s() const = 0;
  // State at time t in [0, duration_s()] (clamped). Any output may be null.
  virtual void evaluate(double t, double* q, double* qd, double* qdd) const = 0;
};

}  // namespace knotspan
