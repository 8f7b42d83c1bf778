#pragma once
// `bench --micro`: the cost of one QP subproblem on a real kitchen linearisation (knotspan's SQP), next to
// what SLSQP spends per evaluation outside the constraint function.
#include "cli_common.hpp"

namespace knotspan::cli {

void micro_qp_benchmark(const LoadedWorld& world, const TaskSet& tasks, const ProblemOptions& options);

}  // namespace knotspan::cli
