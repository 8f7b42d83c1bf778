#pragma once
// Loads the project's URDF straight into MuJoCo 2.2: the independent reference for kinematics and dynamics.
#include <mujoco/mujoco.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "support/test_paths.hpp"

namespace knotspan::test {

// MuJoCo's default error handler waits for Enter; a test must fail instead of hanging.
inline void mujoco_test_error(const char* msg) {
  std::fprintf(stderr, "MuJoCo error: %s\n", msg);
  std::abort();
}

struct MujocoRobot {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  explicit MujocoRobot(const std::string& urdf) {
    mju_user_error = mujoco_test_error;
    char err[1000] = "";
    m = mj_loadXML(urdf.c_str(), nullptr, err, sizeof(err));
    if (!m) {
      std::fprintf(stderr, "mj_loadXML(%s): %s\n", urdf.c_str(), err);
      std::abort();
    }
    // Pure rigid-body dynamics: no joint limits, contacts or passive forces in the comparison.
    m->opt.disableflags |= mjDSBL_CONSTRAINT | mjDSBL_PASSIVE | mjDSBL_CONTACT;
    d = mj_makeData(m);
  }
  ~MujocoRobot() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
  MujocoRobot(const MujocoRobot&) = delete;
  MujocoRobot& operator=(const MujocoRobot&) = delete;
};

}  // namespace knotspan::test
