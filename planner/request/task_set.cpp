#include "planner/request/task_set.hpp"

#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "planner/formats/file_formats.hpp"
#include "planner/request/moveit_request.hpp"
#include "planner/util/errors.hpp"
#include "planner/util/yaml_reader.hpp"

namespace knotspan {

namespace {

JointVector read_vector(const YamlField& f, const std::vector<int>& order, int dof) {
  std::vector<double> v = f.as_numbers();
  if (static_cast<int>(v.size()) != dof)
    f.fail("expected " + std::to_string(dof) + " joint values, got " + std::to_string(v.size()));
  JointVector out(dof);
  for (int i = 0; i < dof; ++i) out[order[i]] = v[i];
  return out;
}

BoundaryState read_state(const YamlField& f, const std::vector<int>& order, int dof) {
  if (f.is_sequence()) return BoundaryState::at_rest(read_vector(f, order, dof));
  BoundaryState s = BoundaryState::at_rest(read_vector(f["q"], order, dof));
  if (f.has("qd")) s.qd = read_vector(f["qd"], order, dof);
  if (f.has("qdd")) s.qdd = read_vector(f["qdd"], order, dof);
  return s;
}

}  // namespace

TaskSet TaskSet::load(const std::string& file, const RobotModel& robot) {
  if (is_moveit_motion_plan_request(file)) return load_moveit_motion_plan_request(file, robot);
  YamlField root = YamlField::load_file(file, formats::task_file());
  TaskSet set;
  set.file = file;
  const int dof = robot.dof();
  // Optional: the robot the file was made for (its URDF <robot name>); another robot is bad input.
  if (root.has("robot") && root["robot"].as_string() != robot.name)
    root["robot"].fail("the tasks are for robot '" + root["robot"].as_string() + "', not '" + robot.name +
                       "'");
  // Every value below is placed by this list, so it must name each of the robot's joints exactly once: a
  // repeated name would leave another joint at 0 and plan a motion nobody wrote.
  YamlField jf = root["joints"];
  std::vector<int> order;
  std::vector<bool> named(dof, false);
  for (std::size_t i = 0; i < jf.size(); ++i) {
    std::string n = jf.at(i).as_string();
    int idx = robot.joint_index(n);
    if (idx < 0) jf.at(i).fail("joint '" + n + "' is not a joint of robot '" + robot.name + "'");
    if (named[idx]) jf.at(i).fail("joint '" + n + "' is listed twice");
    named[idx] = true;
    set.joints.push_back(n);
    order.push_back(idx);
  }
  for (int j = 0; j < dof; ++j)
    if (!named[j])
      jf.fail("does not list joint '" + robot.bodies[j].joint_name + "' of robot '" + robot.name + "'");
  std::map<std::string, BoundaryState> states;
  if (root.has("states")) {
    YamlField sf = root["states"];
    for (const std::string& k : sf.keys()) states[k] = read_state(sf[k], order, dof);
  }
  YamlField tf = root["tasks"];
  std::set<std::string> names;
  for (std::size_t i = 0; i < tf.size(); ++i) {
    YamlField t = tf.at(i);
    Task task;
    task.name = t.has("name") ? t["name"].as_string() : "task" + std::to_string(i);
    if (!names.insert(task.name).second)
      (t.has("name") ? t["name"] : t).fail("duplicate task name '" + task.name + "'");
    for (const char* end : {"start", "goal"}) {
      YamlField e = t[end];
      BoundaryState s;
      std::string label;
      if (e.is_scalar()) {
        label = e.as_string();
        auto it = states.find(label);
        if (it == states.end()) e.fail("unknown state '" + label + "'");
        s = it->second;
      } else {
        s = read_state(e, order, dof);
        label = task.name + "." + end;
      }
      check_state(robot, s, file, e.path());
      if (std::string(end) == "start") {
        task.start = s;
        task.start_name = label;
      } else {
        task.goal = s;
        task.goal_name = label;
      }
    }
    set.tasks.push_back(task);
  }
  if (set.tasks.empty()) tf.fail("no tasks");
  return set;
}

}  // namespace knotspan
