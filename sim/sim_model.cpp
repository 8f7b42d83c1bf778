#include "sim/sim_model.hpp"

#include <cstring>
#include <map>

#include "planner/io/atomic_file.hpp"
#include "sim/mjcf_import.hpp"
#include "sim/sim_error.hpp"

namespace knotspan {
namespace {

constexpr const char* kVirtualFile = "knotspan_model.xml";

struct VfsDeleter {
  void operator()(mjVFS* vfs) const {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};

// Compiles MJCF text without touching the file system (mjVFS is ~2 MB, so it lives on the heap).
mjModel* compile(const std::string& xml) {
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kVirtualFile, static_cast<int>(xml.size())) != 0)
    throw SimError("cannot create MuJoCo's in-memory model file");
  const int index = mj_findFileVFS(vfs.get(), kVirtualFile);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[1000] = "";
  std::lock_guard<std::mutex> lock(mujoco_compiler_mutex());
  mjModel* m = mj_loadXML(kVirtualFile, vfs.get(), error, sizeof(error));
  if (!m) throw SimError(std::string("MuJoCo cannot compile the sim model: ") + error);
  return m;
}

}  // namespace

SimModel SimModel::build(const World& world, const SimOptions& options) {
  install_mujoco_handlers();
  SimModel s;
  s.world_ = world;
  s.options_ = options;
  s.xml_ = build_mjcf(world, options);
  const RobotModel& robot = world.robot();
  s.model_.reset(compile(s.xml_));
  const mjModel* m = s.model_.get();
  if (m->nu != robot.dof())
    throw SimError("sim model has " + std::to_string(m->nu) + " actuators, robot has " +
                   std::to_string(robot.dof()) + " joints");
  for (const Body& b : robot.bodies) {
    const int j = mj_name2id(m, mjOBJ_JOINT, b.joint_name.c_str());
    const int a = mj_name2id(m, mjOBJ_ACTUATOR, b.joint_name.c_str());
    if (j < 0 || a < 0 || m->jnt_type[j] != mjJNT_HINGE)
      throw SimError("joint '" + b.joint_name + "' is not a hinge with a motor in the sim model");
    s.qpos_adr_.push_back(m->jnt_qposadr[j]);
    s.dof_adr_.push_back(m->jnt_dofadr[j]);
    s.actuator_.push_back(a);
  }
  s.tcp_site_ = mj_name2id(m, mjOBJ_SITE, kTcpSite);
  const std::string robot_prefix = kRobotGeomPrefix, scene_prefix = kSceneGeomPrefix;
  std::map<std::string, int> shape_index, obstacle_index;
  for (std::size_t i = 0; i < robot.shapes.size(); ++i) shape_index[robot_prefix + robot.shapes[i].name] = int(i);
  const Scene& scene = world.scene();
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    const Obstacle& o = scene.obstacles[i];
    if (o.kind != ObstacleKind::kOccupancy) {
      obstacle_index[scene_prefix + o.name] = int(i);
      continue;
    }
    for (std::size_t k = 0; k < o.voxels.boxes.size(); ++k)
      obstacle_index[scene_prefix + o.name + "/" + std::to_string(k)] = int(i);
  }
  auto index_of = [](const std::map<std::string, int>& index, const std::string& name) {
    const auto it = index.find(name);
    return it == index.end() ? -1 : it->second;
  };
  for (int g = 0; g < m->ngeom; ++g) {
    const std::string name = s.geom_name(g);
    s.geom_robot_.push_back(name.rfind(robot_prefix, 0) == 0);
    s.geom_scene_.push_back(name.rfind(scene_prefix, 0) == 0);
    s.geom_shape_.push_back(s.geom_robot_.back() ? index_of(shape_index, name) : -1);
    s.geom_obstacle_.push_back(s.geom_scene_.back() ? index_of(obstacle_index, name) : -1);
    // The verifier re-measures every contact of these geoms on the planner's shapes: none may be unknown.
    if ((s.geom_robot_.back() && s.geom_shape_.back() < 0) || (s.geom_scene_.back() && s.geom_obstacle_.back() < 0))
      throw SimError("sim geom '" + name + "' stands for no planner shape");
  }
  return s;
}

void SimModel::write_xml(const std::string& path) const {
  write_file_atomically(path, xml_);
}

std::string SimModel::geom_name(int geom) const {
  const char* name = mj_id2name(model_.get(), mjOBJ_GEOM, geom);
  return name ? name : "geom" + std::to_string(geom);
}

SimData::SimData(const SimModel& model) : data_(mj_makeData(model.model())) {
  if (!data_) throw SimError("MuJoCo cannot allocate mjData");
}

}  // namespace knotspan
