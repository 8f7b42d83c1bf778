#include "sim/plant_study.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "planner/util/errors.hpp"
#include "planner/util/number_text.hpp"

namespace knotspan {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int thread_count(int requested) {
  if (requested > 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

// A run is one thread's from start to end, so its CPU time is its own, whatever else the machine runs.
double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Runs every plant, `threads` at a time; with `stop_at_failure` the remaining runs are skipped once one
// fails (their entries stay unpassed with an empty `first`): a margin probe only needs to know whether all
// pass.
std::vector<PlantRun> run_all(const SimModel& model, const JointTrajectory& traj,
                              const std::vector<PlantSample>& plants, const PlantStudyOptions& o,
                              bool stop_at_failure, const std::function<void()>& one_done = {}) {
  std::vector<PlantRun> runs(plants.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex progress;
  std::exception_ptr error;
  auto work = [&] {
    try {
      PlantScratch scratch(model);  // one allocation per thread, not per run
      for (std::size_t i; (i = next++) < plants.size();) {
        if (stop_at_failure && failed) break;
        runs[i] = run_on_plant(model, traj, plants[i], o, &scratch);
        if (!runs[i].passed) failed = true;
        if (one_done) {
          std::lock_guard<std::mutex> lock(progress);
          one_done();
        }
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(progress);
      if (!error) error = std::current_exception();
      next = plants.size();
    }
  };
  const int n = std::min<int>(thread_count(o.threads), static_cast<int>(std::max<std::size_t>(1, plants.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return runs;
}

bool all_pass(const std::vector<PlantRun>& runs) {
  return std::all_of(runs.begin(), runs.end(), [](const PlantRun& r) { return r.passed; });
}

nlohmann::json run_json(const PlantRun& r) {
  nlohmann::json perturbation = {
      {"payload_kg", r.plant.payload_given ? nlohmann::json(r.plant.payload_kg) : nlohmann::json(nullptr)},
      {"com_offset_m", {r.plant.com_offset_m.x(), r.plant.com_offset_m.y(), r.plant.com_offset_m.z()}},
      {"link_scale", r.plant.link_scale},
      {"viscous_nms", r.plant.viscous_nms},
      {"coulomb_nm", r.plant.coulomb_nm},
      {"armature_kgm2", r.plant.armature_kgm2},
      {"delay_ms", r.plant.delay_ms},
      {"noise_rad", r.plant.noise_rad}};
  nlohmann::json j = {{"label", r.plant.label},
                      {"passed", r.passed},
                      {"plant", perturbation},
                      {"violations", r.violations},
                      {"max_tcp_tracking_error_m", r.max_tcp_tracking_error_m},
                      {"max_tracking_clearance_ratio", r.max_tracking_clearance_ratio},
                      {"tracking_clearance_subject", r.tracking_clearance_subject},
                      {"max_torque_ratio", r.max_torque_ratio},
                      {"min_contact_distance_m", std::isfinite(r.min_contact_distance_m)
                                                     ? nlohmann::json(r.min_contact_distance_m)
                                                     : nlohmann::json(nullptr)},
                      {"wall_s", r.wall_s},
                      {"cpu_s", r.cpu_s}};
  if (!r.first.check.empty())
    j["first_violation"] = {{"check", r.first.check},
                            {"subject", r.first.subject},
                            {"time_s", r.first.first_time},
                            {"worst_value", r.first.worst_value},
                            {"limit", r.first.limit}};
  return j;
}

// The study's options with the tube of this plan when its rule needs one and the caller gave none.
PlantStudyOptions with_tube(const SimModel& model, const JointTrajectory& traj, const PlantStudyOptions& o) {
  PlantStudyOptions out = o;
  if (o.tracking == TrackingRule::kClearance && !o.verify.clearance_tube)
    out.verify.clearance_tube = std::make_shared<const ClearanceTube>(
        clearance_tube(model.robot(), model.scene(), traj, model.timestep()));
  if (o.tracking != TrackingRule::kClearance) out.verify.clearance_tube = nullptr;
  return out;
}

}  // namespace

const char* tracking_rule_name(TrackingRule r) { return r == TrackingRule::kClearance ? "clearance" : "tcp"; }

// Under the clearance rule a run stops at the tube's first breach, and while the tube holds every shape is
// farther from what it cleared than it moved: no two shapes touch, so a contact MuJoCo would compute could
// only be one of its early ones (capsule-cylinder pairs up to 1.94 mm before touch) pushing where nothing
// touches. Collision detection was also 62 % of a kitchen run's time.
bool contacts_simulated(TrackingRule r) { return r != TrackingRule::kClearance; }

TrackingRule parse_tracking_rule(const std::string& name, const std::string& field) {
  if (name == "clearance") return TrackingRule::kClearance;
  if (name == "tcp") return TrackingRule::kTcpBound;
  throw_input_error("", field, "'" + name + "' is not a tracking rule (clearance, tcp)");
}

void check_plant_study_options(const PlantStudyOptions& o, bool as_flags) {
  const auto name = [as_flags](const char* flag, const char* argument) { return as_flags ? flag : argument; };
  const double bandwidth_hz = o.execution.bandwidth / (2.0 * M_PI);
  if (!(bandwidth_hz > 0.0 && bandwidth_hz <= 100.0 + 1e-9))
    throw_input_error("", name("--bandwidth-hz", "bandwidth_hz"), number_text(bandwidth_hz) + " must be in (0, 100] Hz");
  if (!(o.execution.integral_hz >= 0.0 && o.execution.integral_hz < bandwidth_hz))
    throw_input_error("", name("--integral-hz", "integral_hz"),
                      number_text(o.execution.integral_hz) + " Hz must be >= 0 and below the bandwidth (" +
                          number_text(bandwidth_hz) + " Hz): the loop is unstable above");
  if (o.samples < 0 || o.samples > kMaxPlantSamples)
    throw_input_error("", name("--samples", "samples"),
                      std::to_string(o.samples) + " must be in [0, " + std::to_string(kMaxPlantSamples) +
                          "] (kMaxPlantSamples)");
  if (o.threads < 0) throw_input_error("", "threads", "must not be negative");
  if (!(o.max_margin_scale > 0.0 && o.max_margin_scale <= 100.0))
    throw_input_error("", "max margin scale", "must be in (0, 100]");
  if (!(o.max_payload_kg > 0.0 && o.max_payload_kg <= kMaxPlantPayload_kg))
    throw_input_error("", "max payload", "must be in (0, " + number_text(kMaxPlantPayload_kg) + "] kg");
  if (o.margin_steps < 0 || o.margin_steps > 30) throw_input_error("", "margin steps", "must be in [0, 30]");
  check_plant_set(o.set, "", name("--plant", "plant"));
}

const PlantRun& PlantStudy::worst_run() const {
  if (worst < 0) return nominal;
  const int c = static_cast<int>(corners.size());
  return worst < c ? corners[worst] : samples[worst - c];
}

PlantRun run_on_plant(const SimModel& model, const JointTrajectory& trajectory, const PlantSample& plant,
                      const PlantStudyOptions& given, PlantScratch* scratch) {
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0_s = thread_cpu_s();
  const PlantStudyOptions o = with_tube(model, trajectory, given);
  PlantModel owned;
  mjModel* pm = nullptr;
  if (scratch) {
    set_plant_model(scratch->plant.get(), model, plant, scratch->data.get());
    pm = scratch->plant.get();
  } else {
    owned = make_plant_model(model, plant);
    pm = owned.get();
  }
  if (!contacts_simulated(o.tracking)) pm->opt.disableflags |= mjDSBL_CONTACT;
  ExecutionOptions e = o.execution;
  e.plant = pm;
  e.data = scratch ? scratch->data.get() : nullptr;
  e.delay_steps = static_cast<int>(std::lround(plant.delay_ms * 1e-3 / model.timestep()));
  e.noise_rad = plant.noise_rad;
  e.noise_seed = plant.noise_seed;
  VerifyOptions v = o.verify;
  v.keep_series = false;
  v.check_settle_phase = true;
  v.unjudged_checks = {check::kTorqueModel, check::kJointTracking, check::kAcceleration, check::kJerk,
                       check::kTorqueRate, check::kGoal};
  if (o.tracking == TrackingRule::kClearance) v.unjudged_checks.push_back(check::kTcpTracking);
  Verifier verifier(model, trajectory.duration_s(), v);
  e.keep_going = [&verifier] { return !verifier.violated(); };  // the robot stops at its first violation
  const ExecutionResult result = execute(model, trajectory, e, verifier.observer());
  const VerifyReport report = verifier.finish(result);
  PlantRun r;
  r.plant = plant;
  r.passed = report.passed;
  r.violations = static_cast<int>(report.violations.size());
  if (!report.violations.empty()) r.first = report.violations.front();
  r.max_tcp_tracking_error_m = report.max_tcp_tracking_error;
  r.max_tracking_clearance_ratio = report.max_tracking_clearance_ratio;
  r.tracking_clearance_subject = report.max_tracking_clearance_subject;
  for (const JointSummary& j : report.joints)
    r.max_torque_ratio = std::max(r.max_torque_ratio, j.max_torque_cmd / j.effort_limit);
  r.min_contact_distance_m =
      contacts_simulated(o.tracking) ? report.min_contact_distance : std::numeric_limits<double>::quiet_NaN();
  r.wall_s = seconds_since(t0);
  r.cpu_s = thread_cpu_s() - cpu0_s;
  return r;
}

PlantStudy run_plant_study(const SimModel& model, const JointTrajectory& trajectory,
                           const PlantStudyOptions& given, const PlantProgress& progress) {
  check_plant_study_options(given);
  const PlantStudyOptions o = with_tube(model, trajectory, given);  // once for every run of the study
  const auto t0 = std::chrono::steady_clock::now();
  const int n = model.dof();
  PlantStudy s;
  s.controller = controller_name(o.execution.controller);
  s.set_text = plant_set_text(o.set);

  std::vector<PlantSample> plants = {nominal_plant(n)};
  for (PlantSample& c : plant_corners(o.set, n, o.seed)) plants.push_back(std::move(c));
  const std::size_t corner_count = plants.size() - 1;
  for (int i = 0; i < o.samples; ++i) plants.push_back(plant_sample(o.set, n, o.seed, i));
  int done = 0;
  const int planned = static_cast<int>(plants.size());
  std::vector<PlantRun> runs = run_all(model, trajectory, plants, o, false, [&] {
    if (progress) progress(++done, planned);
  });
  s.nominal = runs[0];
  s.corners.assign(runs.begin() + 1, runs.begin() + 1 + static_cast<long>(corner_count));
  s.samples.assign(runs.begin() + 1 + static_cast<long>(corner_count), runs.end());
  s.runs = planned;
  s.passed = static_cast<int>(std::count_if(runs.begin(), runs.end(), [](const PlantRun& r) { return r.passed; }));
  // The worst: the earliest first violation; if none failed, the largest TCP tracking error.
  for (int i = 0; i + 1 < planned; ++i) {
    const PlantRun& r = runs[i + 1];
    if (s.worst < 0) {
      s.worst = i;
      continue;
    }
    const PlantRun& w = runs[s.worst + 1];
    const bool worse = r.passed != w.passed ? !r.passed
                       : !r.passed        ? r.first.first_time < w.first.first_time
                       : o.tracking == TrackingRule::kClearance
                           ? r.max_tracking_clearance_ratio > w.max_tracking_clearance_ratio
                           : r.max_tcp_tracking_error_m > w.max_tcp_tracking_error_m;
    if (worse) s.worst = i;
  }

  if (o.margins) {
    s.margins = true;
    auto corners_pass = [&](double scale) {
      const std::vector<PlantSample> c = plant_corners(scaled(o.set, scale), n, o.seed);
      s.margin_runs += static_cast<int>(c.size());
      return all_pass(run_all(model, trajectory, c, o, true));
    };
    if (s.nominal.passed) {
      double lo = 0.0, hi = o.max_margin_scale;
      if (corners_pass(std::min(1.0, hi))) {
        lo = std::min(1.0, hi);
        if (corners_pass(hi)) lo = hi, s.margin_scale_capped = true;
      } else {
        hi = std::min(1.0, hi);
      }
      for (int k = 0; k < o.margin_steps && !s.margin_scale_capped; ++k) {
        const double mid = 0.5 * (lo + hi);
        (corners_pass(mid) ? lo : hi) = mid;
      }
      s.margin_scale = lo;

      auto payload_passes = [&](double kg) {
        ++s.margin_runs;
        return run_on_plant(model, trajectory, payload_plant(n, kg), o).passed;
      };
      double plo = model.robot().payload.mass_kg, phi = o.max_payload_kg;
      if (payload_passes(phi)) {
        plo = phi;
        s.margin_payload_capped = true;
      } else {
        for (int k = 0; k < o.margin_steps + 2; ++k) {
          const double mid = 0.5 * (plo + phi);
          (payload_passes(mid) ? plo : phi) = mid;
        }
      }
      s.margin_payload_kg = plo;
    }
  }
  s.wall_s = seconds_since(t0);
  for (const PlantRun& r : runs) s.cpu_s += r.cpu_s;
  return s;
}

std::string plant_study_json_text(const PlantStudy& s, const PlantStudyOptions& o) {
  nlohmann::json corners = nlohmann::json::array(), samples = nlohmann::json::array();
  for (const PlantRun& r : s.corners) corners.push_back(run_json(r));
  for (const PlantRun& r : s.samples) samples.push_back(run_json(r));
  nlohmann::json j = {
      {"controller", s.controller},
      {"integral_hz", o.execution.integral_hz},
      {"bandwidth_hz", o.execution.bandwidth / (2.0 * M_PI)},
      {"plant_set", {{"source", o.set.source}, {"text", s.set_text}}},
      {"seed", o.seed},
      {"samples", o.samples},
      {"tracking", tracking_rule_name(o.tracking)},
      {"contacts_simulated", contacts_simulated(o.tracking)},
      {"max_tcp_tracking_error_m", o.tracking == TrackingRule::kTcpBound ? nlohmann::json(o.verify.max_tcp_tracking_error)
                                                                         : nlohmann::json(nullptr)},
      {"runs", s.runs},
      {"passed", s.passed},
      {"pass_rate", s.runs > 0 ? static_cast<double>(s.passed) / s.runs : 0.0},
      {"all_passed", s.passed == s.runs},
      {"nominal", run_json(s.nominal)},
      {"worst", s.worst < 0 ? nlohmann::json(nullptr) : run_json(s.worst_run())},
      {"corners", corners},
      {"sample_runs", samples},
      {"wall_s", s.wall_s},
      {"cpu_s", s.cpu_s}};
  if (s.margins)
    j["margins"] = {{"scale", s.margin_scale},
                    {"scale_at_least", s.margin_scale_capped},
                    {"payload_kg", s.margin_payload_kg},
                    {"payload_at_least", s.margin_payload_capped},
                    {"runs", s.margin_runs}};
  else
    j["margins"] = nullptr;
  return j.dump(2) + "\n";
}

std::string plant_study_csv_text(const PlantStudy& s) {
  std::ostringstream os;
  os << "label,passed,first_violation,first_time_s,payload_kg,com_dx_m,com_dy_m,com_dz_m,link_scale_min,"
        "link_scale_max,viscous_nms,coulomb_nm,armature_kgm2,delay_ms,noise_rad,max_tcp_tracking_error_m,"
        "max_tracking_clearance_ratio,tracking_clearance_subject,max_torque_ratio,min_contact_distance_m\n";
  auto row = [&](const PlantRun& r) {
    const auto [lo, hi] = std::minmax_element(r.plant.link_scale.begin(), r.plant.link_scale.end());
    os << r.plant.label << ',' << (r.passed ? 1 : 0) << ','
       << (r.first.check.empty() ? "" : r.first.check + " " + r.first.subject) << ','
       << (r.first.check.empty() ? "" : exact_number_text(r.first.first_time)) << ','
       << (r.plant.payload_given ? exact_number_text(r.plant.payload_kg) : "") << ','
       << exact_number_text(r.plant.com_offset_m.x()) << ',' << exact_number_text(r.plant.com_offset_m.y()) << ','
       << exact_number_text(r.plant.com_offset_m.z()) << ',' << exact_number_text(*lo) << ','
       << exact_number_text(*hi) << ',' << exact_number_text(r.plant.viscous_nms) << ','
       << exact_number_text(r.plant.coulomb_nm) << ',' << exact_number_text(r.plant.armature_kgm2) << ','
       << exact_number_text(r.plant.delay_ms) << ',' << exact_number_text(r.plant.noise_rad) << ','
       << exact_number_text(r.max_tcp_tracking_error_m) << ',' << exact_number_text(r.max_tracking_clearance_ratio)
       << ',' << r.tracking_clearance_subject << ',' << exact_number_text(r.max_torque_ratio) << ','
       << (std::isfinite(r.min_contact_distance_m) ? exact_number_text(r.min_contact_distance_m) : "") << '\n';
  };
  row(s.nominal);
  for (const PlantRun& r : s.corners) row(r);
  for (const PlantRun& r : s.samples) row(r);
  return os.str();
}

}  // namespace knotspan
