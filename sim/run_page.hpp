#pragma once
// report.html of one verified run, beside verify.json: the verdict on top (static HTML), a 3-D replay of the
// executed motion and one chart per constraint family against its limit, on one time slider (report/src).
//
// What the page holds, all computed here from MuJoCo's and the planner's own data:
//   - frames every 1 / kPageFrameRateHz s of the verifier's series (fewer when the run is long, so that there
//     are at most kMaxPageFrames), plus the first, last and worst step of every violation;
//   - per frame, the pose of every body that carries a drawn geom (MuJoCo's forward kinematics of the
//     executed joint angles), the contacts MuJoCo reports there, the planned TCP (planner FK of the desired
//     angles) and the executed one (MuJoCo's tcp site), and the clearances to the scene and to the robot
//     itself (the planner's distance functions on its collision shapes);
//   - the geoms MuJoCo simulated: the robot's collision shapes, its URDF geoms (meshes where the URDF has
//     them) and every obstacle as MuJoCo saw it (meshes as vertex and face arrays, occupancy maps as their
//     merged boxes), up to kMaxPageMeshTriangles triangles of meshes; at most kMaxPageContacts contacts a
//     frame, the deepest;
//   - per family and frame, the value at the frame's step and whether any physics step of the frame's bin
//     broke the verifier's rule for it: a violation between frames still shades its bin.
// So the page's size grows with the frames (~100 bytes per body and frame) and the meshes, not with the
// physics rate.
#include <limits>
#include <string>
#include <vector>

#include "sim/sim_model.hpp"
#include "sim/verifier.hpp"
#include "sim/verify_report.hpp"

namespace knotspan {

inline constexpr const char* kReportPageFile = "report.html";
inline constexpr double kPageFrameRateHz = 100.0;
inline constexpr int kMaxPageFrames = 2000;
inline constexpr long kMaxPageMeshTriangles = 200000;
inline constexpr int kMaxPageContacts = 16;

// What the page says about the run beyond the verification: what the caller knows of the plan. Empty strings
// and NaN numbers are shown as "not recorded" (a trajectory from another planner has no solver).
struct RunFacts {
  std::string title;  // e.g. "kitchen task 27 (start3 -> goal3)"
  std::string robot, scene;
  std::string payload = "none declared";  // payload_text() of the robot
  std::string method, solver, status;
  double duration_s = std::numeric_limits<double>::quiet_NaN();
  double compute_s = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::string> notes;
};

// The page of `report`, executed on `model` and judged with `options` (its bounds draw the limit lines and
// the shading). The series should hold every step (VerifyOptions::csv_stride 1) for the shading to see every
// step; an empty series gives the header alone.
std::string run_page_text(const SimModel& model, const VerifyReport& report, const VerifyOptions& options,
                          const RunFacts& facts);

}  // namespace knotspan
