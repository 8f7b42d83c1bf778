#include "sim/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include "planner/robot/kinematics.hpp"
#include "planner/util/errors.hpp"
#include "sim/frame_writers.hpp"
#include "sim/osmesa_context.hpp"
#include "sim/sim_error.hpp"

namespace knotspan {
namespace {

constexpr int kMaxSceneGeoms = 4000;
constexpr int kTcpPathPoints = 150;

// MuJoCo's visualisation state, freed in the right order (GL objects before the context goes away).
struct MujocoView {
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext context;
  MujocoView(const mjModel* m, int multisamples) {
    mjv_defaultScene(&scene);
    mjv_defaultCamera(&camera);
    mjv_defaultOption(&option);
    mjr_defaultContext(&context);
    mjv_makeScene(m, &scene, kMaxSceneGeoms);
    // The offscreen buffer's sample count is read from the model; a copy keeps the SimModel untouched.
    mjModel* copy = mj_copyModel(nullptr, m);
    copy->vis.quality.offsamples = multisamples;
    try {
      mjr_makeContext(copy, &context, mjFONTSCALE_100);
    } catch (...) {
      mj_deleteModel(copy);
      mjr_freeContext(&context);
      mjv_freeScene(&scene);
      throw;
    }
    mj_deleteModel(copy);
  }
  ~MujocoView() {
    mjr_freeContext(&context);
    mjv_freeScene(&scene);
  }
};

std::vector<Eigen::Vector3d> tcp_path(const RobotModel& robot, const JointTrajectory& traj) {
  std::vector<Eigen::Vector3d> points;
  JointVector q(robot.dof());
  FrameState fs;
  for (int i = 0; i <= kTcpPathPoints; ++i) {
    traj.evaluate(traj.duration_s() * i / kTcpPathPoints, q.data(), nullptr, nullptr);
    forward_kinematics(robot, q.data(), fs);
    points.push_back(tcp_position(robot, fs));
  }
  return points;
}

void add_path(mjvScene& scene, const std::vector<Eigen::Vector3d>& points) {
  const mjtNum size[3] = {0.006, 0.006, 0.006};
  const float rgba[4] = {1.0f, 0.55f, 0.1f, 0.9f};
  for (const Eigen::Vector3d& p : points) {
    if (scene.ngeom >= scene.maxgeom) return;
    mjvGeom* g = scene.geoms + scene.ngeom++;
    mjv_initGeom(g, mjGEOM_SPHERE, size, p.data(), nullptr, rgba);
    g->category = mjCAT_DECOR;
  }
}

// Joint positions shown at time t: the executed series (nearest stored step) or the planned spline.
void pose_at(const JointTrajectory& traj, const VerifyReport* executed, double t, JointVector& q) {
  if (executed && !executed->series.empty()) {
    const auto& s = executed->series;
    auto it =
        std::lower_bound(s.begin(), s.end(), t, [](const VerifySample& v, double x) { return v.t < x; });
    if (it == s.end()) --it;
    q = it->q;
  } else {
    traj.evaluate(std::min(t, traj.duration_s()), q.data(), nullptr, nullptr);
  }
}

}  // namespace

void check_render_options(const RenderOptions& o, int max_width, int max_height, bool as_flags) {
  auto size = [&](int value, int max, const char* field) {
    if (value < 2 || value > max || value % 2 != 0)
      throw_input_error("", as_flags ? std::string("--") + field : field,
                        "must be an even number in [2, " + std::to_string(max) + "] (got " +
                            std::to_string(value) + ")");
  };
  size(o.width, max_width, "width");
  size(o.height, max_height, "height");
  if (!(o.fps >= 1.0 && o.fps <= kMaxRenderFps)) {
    std::ostringstream os;
    os << "must be in [1, " << kMaxRenderFps << "] frames per second (got " << o.fps << ")";
    throw_input_error("", as_flags ? "--fps" : "fps", os.str());
  }
  if (o.video_name.empty() || o.video_name.find('/') != std::string::npos)
    throw_input_error("", "video_name", "must be a file name without a folder (got '" + o.video_name + "')");
}

RenderStats render(const SimModel& sim, const JointTrajectory& traj, const RenderOptions& options,
                   const VerifyReport* executed, OutputFolder* folder) {
  install_mujoco_handlers();
  const auto start = std::chrono::steady_clock::now();
  const mjModel* m = sim.model();
  const int w = options.width, h = options.height;
  if (w <= 0 || h <= 0 || w > m->vis.global.offwidth || h > m->vis.global.offheight)
    throw SimError("render size " + std::to_string(w) + "x" + std::to_string(h) +
                   " must be positive and at most "
                   "the model's offscreen size " +
                   std::to_string(m->vis.global.offwidth) + "x" + std::to_string(m->vis.global.offheight) +
                   " (SimOptions::offscreen_width/height)");
  if (!(options.fps > 0.0)) throw SimError("render fps must be positive");
  if (traj.dof() != sim.dof()) throw SimError("trajectory and sim model have different joint counts");
  int camera = -1;
  if (!options.camera.empty()) {
    camera = mj_name2id(m, mjOBJ_CAMERA, options.camera.c_str());
    if (camera < 0) throw SimError("render camera '" + options.camera + "' is not in the sim model");
  }
  int frames =
      std::max(1, static_cast<int>(std::lround((traj.duration_s() + options.hold_time) * options.fps)) + 1);
  if (options.max_frames > 0) frames = std::min(frames, options.max_frames);

  RenderStats stats;
  stats.width = w;
  stats.height = h;
  // Without a folder of the caller's, this call stages and commits its own files. Declared before the
  // writer, so that ffmpeg is gone before an uncommitted temporary is removed.
  if (!folder) std::filesystem::create_directories(options.out_dir);
  std::vector<std::unique_ptr<StagedFile>> own_files;
  auto stage = [&](const std::string& name) -> StagedFile& {
    if (folder) return folder->stage(name);
    own_files.push_back(std::make_unique<StagedFile>((std::filesystem::path(options.out_dir) / name).string()));
    return *own_files.back();
  };
  std::unique_ptr<Mp4Writer> video;
  if (options.write_video) {
    StagedFile& file = stage(options.video_name);
    stats.video_path = file.path();
    video = std::make_unique<Mp4Writer>(file, w, h, options.fps);
  }

  OsmesaContext gl(w, h);
  MujocoView view(m, std::max(0, options.multisamples));
  mjr_setBuffer(mjFB_OFFSCREEN, &view.context);
  if (view.context.currentBuffer != mjFB_OFFSCREEN)
    throw SimError("MuJoCo could not select its offscreen buffer");
  if (camera >= 0) {
    view.camera.type = mjCAMERA_FIXED;
    view.camera.fixedcamid = camera;
  }
  for (int g = 0; g < mjNGROUP; ++g) view.option.geomgroup[g] = 0;
  view.option.geomgroup[kSceneGeomGroup] = 1;
  view.option.geomgroup[kRobotVisualGroup] = options.show_robot;
  view.option.geomgroup[kRobotCollisionGroup] = options.show_collision_geoms;
  view.option.flags[mjVIS_CONTACTPOINT] = options.show_contacts;
  const std::vector<Eigen::Vector3d> path =
      options.show_tcp_path ? tcp_path(sim.robot(), traj) : std::vector<Eigen::Vector3d>{};

  SimData data(sim);
  mjData* d = data.get();
  JointVector q(sim.dof());
  const mjrRect viewport = {0, 0, w, h};
  std::vector<unsigned char> raw(static_cast<std::size_t>(w) * h * 3), frame(raw.size());
  const std::size_t row = static_cast<std::size_t>(w) * 3;
  for (int k = 0; k < frames; ++k) {
    pose_at(traj, executed, k / options.fps, q);
    for (int i = 0; i < sim.dof(); ++i) d->qpos[sim.qpos_address(i)] = q[i];
    mj_forward(m, d);  // kinematics (and contacts, for show_contacts) of the shown pose
    mjv_updateScene(m, d, &view.option, nullptr, &view.camera, mjCAT_ALL, &view.scene);
    add_path(view.scene, path);
    mjr_render(viewport, &view.scene, &view.context);
    mjr_readPixels(raw.data(), nullptr, viewport, &view.context);
    for (int y = 0; y < h; ++y)  // GL rows run bottom-up
      std::copy_n(raw.data() + (h - 1 - y) * row, row, frame.data() + y * row);
    if (options.on_frame) options.on_frame(k, frame);
    if (video) video->write(frame);
    if (options.write_pngs) {
      char name[32];
      std::snprintf(name, sizeof(name), kFrameFilePattern, k);
      StagedFile& file = stage(name);
      file.write(png_bytes(frame, w, h));
      file.close(false);  // hundreds of frames: no descriptor held, no fsync each
      stats.png_paths.push_back(file.path());
    }
  }
  if (video) video->close();
  // The frames, then the video: the video's name appears last, once everything it stands for is there.
  for (std::size_t i = options.write_video ? 1 : 0; i < own_files.size(); ++i) own_files[i]->commit();
  if (options.write_video && !own_files.empty()) own_files.front()->commit();
  stats.frames = frames;
  stats.video_duration = frames / options.fps;
  stats.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  stats.frames_per_second = frames / std::max(stats.wall_time, 1e-9);
  return stats;
}

}  // namespace knotspan
