// `knotspan info`: what the robot, scene and task files hold, and the clearance of a task's states.
#include <cstdio>

#include "cli_common.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "planner/robot/kinematics.hpp"
#include "planner/world/clearance_text.hpp"

namespace knotspan::cli {

namespace {

void print_state(const LoadedWorld& w, const char* label, const BoundaryState& s) {
  FrameState fs;
  forward_kinematics(w.robot(), s.q.data(), fs);
  const Eigen::Vector3d p = tcp_position(w.robot(), fs);
  std::printf("  %-6s tcp (%.4f, %.4f, %.4f) m; %s\n", label, p.x(), p.y(), p.z(),
              clearance_text(w.robot(), w.scene(), s.q.data()).c_str());
}

}  // namespace

void add_info_command(CLI::App& root, int& exit_code) {
  auto* cmd = root.add_subcommand("info", "summarise the robot, scene and a task (clearance of its states)");
  auto models = std::make_shared<ModelArgs>();
  auto task = std::make_shared<TaskArgs>();
  models->add(*cmd);
  task->add(*cmd);
  cmd->callback([models, task, &exit_code] {
    LoadedWorld w = load_world(*models);
    const RobotModel& r = w.robot();
    std::printf("robot %s (%s): %d joints, %zu links, %zu collision shapes (%zu vs scene), %zu self pairs\n",
                r.name.c_str(), r.files.urdf.c_str(), r.dof(), r.links.size(), r.shapes.size(),
                r.external_shapes.size(), r.self_pairs.size());
    for (const Body& b : r.bodies)
      std::printf("  %-20s [%7.3f, %7.3f] rad  %5.2f rad/s  %5.2f rad/s^2  %6.1f N m  mass %.4g kg\n",
                  b.joint_name.c_str(), b.limits.lower, b.limits.upper, b.limits.velocity,
                  b.limits.acceleration, b.limits.effort, b.mass);
    if (r.has_jerk_limits()) {
      std::printf("  jerk limits (rad/s^3, planned and verified):");
      for (const Body& b : r.bodies) std::printf(" %s %.6g", b.joint_name.c_str(), b.limits.jerk);
      std::printf("\n");
    } else {
      std::printf("  jerk limits: none (the side file gives no jerk_limits; jerk is neither planned nor checked)\n");
    }
    if (r.has_torque_rate_limits()) {
      std::printf("  torque-rate limits (N m/s, planned and verified):");
      for (const Body& b : r.bodies) std::printf(" %s %.6g", b.joint_name.c_str(), b.limits.torque_rate);
      std::printf("\n");
    } else {
      std::printf("  torque-rate limits: none (the side file gives no torque_rate_limits; not planned nor checked)\n");
    }
    if (!r.drive_source.empty()) {
      std::printf("  joint dynamics (planned and simulated; %s):\n", r.drive_source.c_str());
      for (const Body& b : r.bodies)
        std::printf("  %-20s armature %.4g kg m^2, viscous %.4g N m s/rad, coulomb %.4g N m\n", b.joint_name.c_str(),
                    b.drive.armature_kgm2, b.drive.viscous_nms, b.drive.coulomb_nm);
    } else {
      std::printf("  joint dynamics: none (no joint_dynamics in the side file, no <dynamics> in the URDF: rotor "
                  "inertia and friction are neither planned nor simulated)\n");
    }
    std::printf("  files: %s (%s)\n", robot_files_text(r).c_str(), origin_text(w).c_str());
    std::printf("  tcp %s, speed limit %.2f m/s\n", r.links[r.tcp_link].name.c_str(), r.tcp_speed_limit);
    if (r.tool)
      std::printf("  tool %s on %s: %.3f kg, %zu shapes, tcp (%.4f, %.4f, %.4f) m in the tool frame\n",
                  r.tool->name.c_str(), r.links[r.tool_mount_link].name.c_str(), r.tool->mass,
                  r.tool->shapes.size(), r.tool->tcp.x(), r.tool->tcp.y(), r.tool->tcp.z());
    std::printf("scene %s (%s, %s): %zu obstacles\n", w.scene().name.c_str(), w.scene().file.c_str(),
                w.scene_origin.c_str(), w.scene().obstacles.size());
    for (const Obstacle& o : w.scene().obstacles)
      std::printf("  %-24s %s\n", o.name.c_str(), kind_name(o.kind));
    Task t = resolve_task(*task, r);
    std::printf("task %s: %s -> %s\n", t.name.c_str(), t.start_name.c_str(), t.goal_name.c_str());
    print_state(w, "start", t.start);
    print_state(w, "goal", t.goal);
    exit_code = kOk;
  });
}

}  // namespace knotspan::cli
