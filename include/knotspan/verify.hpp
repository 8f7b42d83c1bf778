#pragma once
// knotspan's public header for verification in MuJoCo: SimModel::build(world), verify() (no files) and
// execute_and_verify() (model.xml, verify.json, verify.csv, verify.png, report.html), their options and the report.
#include "sim/sim_model.hpp"
#include "sim/verifier.hpp"
