#include "python/src/plan_result.hpp"

#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "planner/io/plan_status_json.hpp"
#include "planner/util/errors.hpp"

namespace knotspan::python {

namespace {

// The reader and writer work on files: each call gets its own folder (mkdtemp), so threads never share one.
class TempFolder {
 public:
  TempFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "knotspan-py-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot create a temporary folder in " + pattern);
    path_ = pattern;
  }
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file() const { return path_ + "/trajectory.json"; }

 private:
  std::string path_;
};

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

// The planner's fields trajectory.json carries beside the spline (written only for a planned trajectory).
void read_verdict(const nlohmann::json& j, PlanResult& r) {
  if (!j.is_object() || !j.contains("success")) return;
  r.has_verdict = true;
  r.plan.success = j.value("success", false);
  r.plan.success_loose = j.value("success_loose", false);
  if (j.contains("worst_margins") && j["worst_margins"].is_object())
    for (const auto& [k, v] : j["worst_margins"].items())
      if (v.is_number()) r.plan.check.family_worst[k] = v.get<double>();
  if (j.contains("notes") && j["notes"].is_array())
    for (const auto& n : j["notes"])
      if (n.is_string()) r.plan.notes.push_back(n.get<std::string>());
  if (j.contains("solver") && j["solver"].is_object()) {
    const nlohmann::json& s = j["solver"];
    PlanStats& st = r.plan.stats;
    st.solver = s.value("name", std::string());
    st.solver_status = s.value("status", std::string());
    st.n_eval = s.value("n_eval", 0L);
    st.attempts = s.value("attempts", 0);
    st.compute_s = s.value("compute_s", 0.0);
    st.constraint_s = s.value("constraint_s", 0.0);
    st.gradient_s = s.value("gradient_s", 0.0);
    st.solver_s = s.value("solver_s", 0.0);
  }
  const PlanStanding standing = read_standing("", j);
  if (standing.present) {
    r.plan.status = standing.status;
    r.plan.kkt = standing.kkt;
    r.plan.duration_bound = standing.duration_bound;
    r.plan.duration_ratio = standing.duration_ratio;
    r.plan.restoration_used = standing.restoration_used;
  }
}

}  // namespace

std::string to_json(const PlanResult& r) {
  TempFolder tmp;
  TrajectoryRecord rec = r.record;
  rec.trajectory = r.plan.trajectory;
  write_trajectory_json(tmp.file(), rec, r.has_verdict ? &r.plan : nullptr);
  std::ifstream in(tmp.file());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

PlanResult from_json(const std::string& text) {
  TempFolder tmp;
  {
    std::ofstream out(tmp.file());
    out << text;
  }
  PlanResult r;
  try {
    r.record = read_trajectory_json(tmp.file());
  } catch (const InputError& e) {
    // The temporary path means nothing to the caller.
    throw InputError(replace_all(e.what(), tmp.file(), "<json>"));
  }
  r.plan.trajectory = r.record.trajectory;
  r.plan.failure_reason.clear();
  // The reader has validated the text; a verdict field of the wrong type is ignored, not an error.
  read_verdict(nlohmann::json::parse(text, nullptr, false), r);
  return r;
}

}  // namespace knotspan::python
