#pragma once
// Off-screen video of a plan in the sim scene, rendered in software (OSMesa, see osmesa_context.hpp) with
// MuJoCo's renderer from the model's fixed `overview` camera (robot and whole scene in view).
//
// Frame k shows time t_k = k / fps, k = 0 .. round((duration + hold_time) * fps) (capped by max_frames): by
// default the planned spline played back kinematically (q(t), goal held after the end); pass the report of
// an executed run to show what the simulated robot actually did instead.
#include <functional>
#include <string>
#include <vector>

#include "planner/io/output_folder.hpp"
#include "planner/spline/joint_trajectory.hpp"
#include "sim/sim_model.hpp"
#include "sim/verify_report.hpp"

namespace knotspan {

/// The frame rates a video accepts: every frame costs tens of ms in software, and 240 is already 8 times the
/// default.
inline constexpr double kMaxRenderFps = 240.0;
/// Frame files of write_pngs, by frame number.
inline constexpr const char* kFrameFilePattern = "frame_%05d.png";

struct RenderOptions {
  std::string out_dir = "renders";       // created if missing
  std::string video_name = "video.mp4";  // inside out_dir
  int width = 640, height = 480;         ///< even (yuv420p); at most the model's offscreen size
  double fps = 30.0;
  double hold_time = 0.5;  ///< s shown after the trajectory ends
  int max_frames = -1;     ///< > 0: stop after this many frames
  /// MSAA samples of the offscreen buffer. Software rendering cost grows fast with it (640x480 kitchen:
  /// ~31 fps at 0, ~13 at 2, ~10 at 4 on 2 cores, before encoding).
  int multisamples = 2;
  bool write_video = true;               ///< H.264 MP4 through ffmpeg
  bool write_pngs = false;               ///< out_dir/frame_00000.png ...
  bool show_robot = true;                ///< the URDF visual geoms
  bool show_collision_geoms = false;     ///< the capsules the planner and verifier use
  bool show_tcp_path = true;             ///< small spheres along the planned TCP path
  bool show_contacts = false;            ///< MuJoCo's contact points (near contacts within the margin too)
  std::string camera = kOverviewCamera;  ///< a camera of the model; empty: MuJoCo's free camera
  /// Called with each frame (RGB24, top row first), e.g. to inspect pixels.
  std::function<void(int frame, const std::vector<unsigned char>& rgb)> on_frame;
};

struct RenderStats {
  int frames = 0;
  int width = 0, height = 0;
  double video_duration = 0.0;     ///< s of video (frames / fps)
  double wall_time = 0.0;          ///< s, rendering and encoding
  double frames_per_second = 0.0;  ///< frames / wall_time
  std::string video_path;          ///< empty unless write_video
  std::vector<std::string> png_paths;
};

/// InputError naming the field (with `as_flags`, the CLI's flag: --width, --height, --fps) unless the options
/// make a video: width and height even (yuv420p) in [2, max_width] x [2, max_height] (the model's offscreen
/// size, SimOptions::offscreen_width/height), fps in [1, kMaxRenderFps], a plain file name as video_name.
/// Callers that take these from users run it first; render() itself refuses the same as SimError.
void check_render_options(const RenderOptions& options, int max_width, int max_height, bool as_flags = false);

/// Throws SimError (bad size, camera not found, OSMesa/GL failure, ffmpeg missing), OutputError (a file could
/// not be written; nothing half-written stays). The video and the frames are staged (atomic_file.hpp): in
/// `folder` when given, which the caller commits (options.out_dir is then unused); else in out_dir (created if
/// missing), committed when all of them are complete.
RenderStats render(const SimModel& model, const JointTrajectory& trajectory,
                   const RenderOptions& options = {}, const VerifyReport* executed = nullptr,
                   OutputFolder* folder = nullptr);

}  // namespace knotspan
