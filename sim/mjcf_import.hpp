#pragma once
// URDF -> MJCF through MuJoCo's own importer (mj_loadXML + mj_saveLastXML), at full numeric precision.
#include <mutex>
#include <string>

namespace knotspan {

// The MJCF MuJoCo writes for the URDF, with every body pos/quat, joint pos/axis/range and inertial
// pos/quat/mass/diaginertia replaced by the compiled model's values printed with 17 significant digits
// (MuJoCo's writer keeps 6). The URDF's own <mujoco><compiler/> element is not needed: MuJoCo reads a copy
// with knotspan's compiler options set (fusestatic, discardvisual, inertiafromgeom false; strippath false;
// radians; meshdir resolved against the URDF's folder). Throws SimError with MuJoCo's message when the
// import fails.
std::string import_urdf_as_mjcf(const std::string& urdf_path);

// MuJoCo's XML compiler remembers the last model it compiled in a process-wide global (mj_saveLastXML
// reads it); every mj_loadXML in the sim holds this lock so an import cannot save another thread's model.
std::mutex& mujoco_compiler_mutex();

// Shortest text that reads back as exactly `v` (17 significant digits at most).
std::string format_number(double v);

}  // namespace knotspan
