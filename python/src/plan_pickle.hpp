#pragma once
// Pickling knotspan.Plan field by field (exact doubles, NaN kept): every field of the Plan and of its record
// is one row of a table (plan_pickle.cpp), so a field added to the binding is one row added here. The sqp
// warm start (quasi-Newton model, active set) does not travel: an unpickled plan replans from its trajectory,
// as one loaded with Plan.from_json does.
#include <pybind11/pybind11.h>

#include "python/src/plan_result.hpp"

namespace knotspan::python {

inline constexpr int kPlanPickleFormat = 1;

pybind11::dict plan_state(const PlanResult& r);
/// InputError for another format, an unknown field or a malformed value; a field the state lacks keeps its
/// default (a state written before the field existed).
PlanResult plan_from_state(const pybind11::dict& state);

}  // namespace knotspan::python
