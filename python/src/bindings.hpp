#pragma once
// The parts of the knotspan Python module, one concept per file; module.cpp calls them in this order.
#include <pybind11/pybind11.h>

namespace knotspan {
struct VerifyOptions;
}

namespace knotspan::python {

void bind_errors(pybind11::module_& m);   // InputError, SimError (module.cpp)
void bind_options(pybind11::module_& m);  // ProblemOptions, VerifyOptions, SimOptions, ExecutionOptions
void bind_models(pybind11::module_& m);   // Robot, Scene, load_tasks, data_path (bind_models.cpp)
void bind_queries(pybind11::module_& m);  // Robot.fk, Robot.jacobian, clearance (bind_queries.cpp)
void bind_plan(pybind11::module_& m);     // Plan, plan, replan (bind_plan.cpp)
void bind_sim(pybind11::module_& m);      // Verdict, verify, render (bind_sim.cpp)

// knotspan.VerifyOptions(): the C++ defaults without the per-step series (bind_options.cpp).
VerifyOptions python_verify_defaults();

}  // namespace knotspan::python
