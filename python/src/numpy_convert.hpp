#pragma once
// Joint vectors to and from numpy, with the CLI's messages for a wrong length or a non-finite value.
#include <pybind11/numpy.h>

#include <cmath>
#include <string>

#include "planner/robot/robot_model.hpp"
#include "planner/util/errors.hpp"

namespace knotspan::python {

inline pybind11::array_t<double> to_array(const JointVector& v) {
  pybind11::array_t<double> a(v.size());
  for (int i = 0; i < v.size(); ++i) a.mutable_at(i) = v[i];
  return a;
}

// forcecast: lists and integer arrays are accepted as well as float64 arrays.
using InArray = pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>;

inline JointVector from_array(const InArray& a, int dof, const std::string& field) {
  if (a.ndim() != 1 || a.size() != dof)
    throw_input_error("", field,
                      "expected " + std::to_string(dof) + " values, got " +
                          (a.ndim() == 1 ? std::to_string(a.size())
                                         : "an array of " + std::to_string(a.ndim()) + " dimensions"));
  JointVector v(dof);
  for (int i = 0; i < dof; ++i) {
    v[i] = a.at(i);
    if (!std::isfinite(v[i])) throw_input_error("", field, "value " + std::to_string(i) + " is not finite");
  }
  return v;
}

}  // namespace knotspan::python
