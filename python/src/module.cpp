// The knotspan._knotspan extension; knotspan/__init__.py re-exports it with the pure-Python helpers.
#include "planner/io/atomic_file.hpp"
#include "planner/util/errors.hpp"
#include "planner/util/version.hpp"
#include "python/src/bindings.hpp"
#include "sim/sim_error.hpp"

namespace py = pybind11;

namespace knotspan::python {

void bind_errors(py::module_& m) {
  // ValueError / RuntimeError / OSError bases: callers that do not know knotspan still catch them sensibly. The
  // message is e.what(), the same text the CLI prints.
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<SimError>(m, "SimError", PyExc_RuntimeError);
  // OSError: what a failed write is in Python.
  py::register_exception<OutputError>(m, "OutputError", PyExc_OSError);
  m.attr("InputError").attr("__doc__") =
      "Bad input: the message names the file, field or value (the CLI's exit 2).";
  m.attr("SimError").attr("__doc__") = "MuJoCo, OSMesa or ffmpeg failed.";
  m.attr("OutputError").attr("__doc__") =
      "An output could not be written (a full disk, an I/O error); the folder keeps what it held (exit 5).";
}

}  // namespace knotspan::python

PYBIND11_MODULE(_knotspan, m) {
  m.doc() = "knotspan: time-optimal robot arm trajectories (B-spline + SQP), verified in MuJoCo";
  // The same version as knotspan --version and the CMake package: CMake's project(knotspan VERSION ...).
  m.attr("__version__") = knotspan::version();
  knotspan::python::bind_errors(m);
  knotspan::python::bind_options(m);  // first: plan() and verify() default to these types
  knotspan::python::bind_models(m);
  knotspan::python::bind_queries(m);
  knotspan::python::bind_plan(m);
  knotspan::python::bind_sim(m);
}
