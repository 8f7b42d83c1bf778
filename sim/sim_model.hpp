#pragma once
// The compiled MuJoCo model of the planner's robot in the planner's scene, with the index maps the executor,
// verifier and renderer need. Build once, then run any number of executions or renders on it (each creates
// its own mjData; the model itself is never modified, so concurrent runs on one SimModel are fine).
#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "planner/world/world.hpp"
#include "sim/mjcf_builder.hpp"
#include "sim/sim_error.hpp"
#include "sim/sim_options.hpp"

namespace knotspan {

class SimModel {
 public:
  /// Builds the MJCF (see mjcf_builder.hpp) and compiles it; keeps a copy of the world, so planner kinematics
  /// and the sim share its one base pose. Throws SimError.
  static SimModel build(const World& world, const SimOptions& options = {});

  const mjModel* model() const { return model_.get(); }
  const World& world() const { return world_; }
  const RobotModel& robot() const { return world_.robot(); }
  const Scene& scene() const { return world_.scene(); }
  const SimOptions& options() const { return options_; }
  double timestep() const { return model_->opt.timestep; }
  int dof() const { return world_.robot().dof(); }

  /// The MJCF that was compiled; write_xml saves it atomically (e.g. <out>/model.xml; OutputError), loadable by
  /// any MuJoCo >= 2.2.
  const std::string& xml() const { return xml_; }
  void write_xml(const std::string& path) const;

  /// MuJoCo addresses of planner joint i (planner order = RobotModel::bodies order).
  int qpos_address(int joint) const { return qpos_adr_[joint]; }
  int dof_address(int joint) const { return dof_adr_[joint]; }
  int actuator(int joint) const { return actuator_[joint]; }
  int tcp_site() const { return tcp_site_; }

  /// Geom classification, by geom id.
  bool is_robot_geom(int geom) const { return geom_robot_[geom]; }
  bool is_scene_geom(int geom) const { return geom_scene_[geom]; }
  std::string geom_name(int geom) const;  ///< "geom<id>" for unnamed geoms
  /// The planner shape a geom stands for: its index in robot().shapes (a robot collision geom) or in
  /// scene().obstacles (a scene geom; every box of an occupancy map names its map), else -1.
  int robot_shape(int geom) const { return geom_shape_[geom]; }
  int scene_obstacle(int geom) const { return geom_obstacle_[geom]; }

 private:
  struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  std::unique_ptr<mjModel, ModelDeleter> model_;
  World world_;
  SimOptions options_;
  std::string xml_;
  std::vector<int> qpos_adr_, dof_adr_, actuator_;
  std::vector<bool> geom_robot_, geom_scene_;
  std::vector<int> geom_shape_, geom_obstacle_;
  int tcp_site_ = -1;
};

/// RAII mjData for one run on a SimModel.
class SimData {
 public:
  explicit SimData(const SimModel& model);
  ~SimData() { mj_deleteData(data_); }
  SimData(const SimData&) = delete;
  SimData& operator=(const SimData&) = delete;
  mjData* get() const { return data_; }

 private:
  mjData* data_;
};

}  // namespace knotspan
