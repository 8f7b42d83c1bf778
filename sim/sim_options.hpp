#pragma once
// How the MuJoCo model of a robot in a scene is built (see mjcf_builder.hpp).
namespace knotspan {

/// The physics steps a verification accepts, in s. Above 2 ms the PD gains and the between-sample checks
/// lose their footing (below); below 10 us a run only takes longer (100 times the default's steps).
inline constexpr double kMinTimestep_s = 1e-5;
inline constexpr double kMaxTimestep_s = 2e-3;
/// The largest side of MuJoCo's offscreen framebuffer (docs/cli.md, "Bounds"): it holds colour and depth for each
/// of its samples, ~32 bytes a pixel, so 4096 x 4096 is ~0.5 GB (4K video is 3840 x 2160).
inline constexpr int kMaxOffscreenSide = 4096;

struct SimOptions {
  /// Physics step; the executor runs its controller at this rate. Must be in (0, 2 ms]: the PD gains
  /// (executor.hpp) and the between-sample checks assume a step well below the planner's sample spacing.
  double timestep_s = 1e-3;
  /// Contact margin, used with an equal gap: contacts closer than this are reported (so the verifier
  /// sees near misses) but produce force only once the shapes really penetrate.
  double contact_margin_m = 0.005;
  /// Size of MuJoCo's offscreen framebuffer; renders larger than this are refused.
  int offscreen_width = 1280;
  int offscreen_height = 720;
};

/// InputError naming the field (with `as_flags`, the CLI's flag: --timestep) unless the options build a model:
/// timestep_s in [kMinTimestep_s, kMaxTimestep_s], a finite contact margin >= 0, a positive offscreen size.
void check_sim_options(const SimOptions& options, bool as_flags = false);

}  // namespace knotspan
