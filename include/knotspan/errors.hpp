#pragma once
// knotspan's public header for errors: InputError (bad input, naming the file, field or value; the CLI's
// exit 2), OutputError (an output could not be written, e.g. a full disk; exit 5) and SimError (MuJoCo,
// OSMesa or ffmpeg failed).
#include "planner/io/atomic_file.hpp"
#include "planner/util/errors.hpp"
#include "sim/sim_error.hpp"
