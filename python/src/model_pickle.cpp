#include "python/src/model_pickle.hpp"

#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <set>

#include "planner/util/content_hash.hpp"
#include "planner/util/errors.hpp"
#include "python/src/file_bundle.hpp"

namespace py = pybind11;

namespace knotspan::python {

namespace fs = std::filesystem;

namespace {

py::dict bundle_dict(const FileBundle& b) {
  py::dict files;
  for (const BundledFile& f : b.files) files[py::str(f.relative)] = py::bytes(f.bytes);
  return files;
}

void check_format(const py::dict& state, const char* what) {
  if (!state.contains("format") || py::cast<int>(state["format"]) != kModelPickleFormat)
    throw_input_error("", "pickle",
                      std::string("a ") + what + " pickled by another knotspan version (format " +
                          (state.contains("format") ? std::string(py::str(state["format"])) : "none") +
                          ", this one reads " + std::to_string(kModelPickleFormat) + ")");
}

FileBundle bundle_from(const py::dict& state) {
  FileBundle b;
  for (const auto& [name, bytes] : py::cast<py::dict>(state["files"]))
    b.files.push_back(BundledFile{py::cast<std::string>(name), py::cast<std::string>(bytes), ""});
  return b;
}

// A bundled name back to a path in the materialized folder ("" stays "").
std::string in_folder(const std::string& folder, const std::string& relative) {
  return relative.empty() ? "" : (fs::path(folder) / relative).string();
}

// The robot files a scene's robot block leads to (its side file, SRDF and tool as resolved); only those named
// that exist when that robot does not load (the unpickled scene then fails as the original does).
std::vector<std::string> scene_robot_files(const Scene& s) {
  std::vector<std::string> named{s.robot_urdf, s.robot_side, s.robot_srdf, s.robot_tool};
  if (s.robot_urdf.empty()) return {s.robot_tool};
  try {
    const RobotModel r = RobotModel::load(RobotFiles{s.robot_urdf, s.robot_side, s.robot_srdf, s.robot_tool});
    return {r.files.urdf, r.files.side, r.files.srdf, r.files.tool};
  } catch (const InputError&) {
    std::vector<std::string> existing;
    std::error_code ec;
    for (const std::string& f : named)
      if (!f.empty() && fs::is_regular_file(f, ec)) existing.push_back(f);
    return existing;
  }
}

std::vector<std::string> scene_files(const Scene& s) {
  std::vector<std::string> files{s.file};
  for (const Obstacle& o : s.obstacles) {
    files.push_back(o.mesh_file);
    files.push_back(o.occupancy_file);
  }
  for (const std::string& f : scene_robot_files(s)) files.push_back(f);
  return files;
}

bool inside(const std::string& path, const std::string& folder) {
  const std::string p = fs::absolute(path).lexically_normal().string();
  return p.rfind(folder + "/", 0) == 0;
}

}  // namespace

py::dict robot_state(const RobotModel& r) {
  const std::vector<std::string> paths{r.files.urdf, r.files.side, r.files.srdf, r.files.tool};
  const FileBundle b = bundle_files(paths, "Robot");
  py::dict d;
  d["format"] = kModelPickleFormat;
  d["files"] = bundle_dict(b);
  d["urdf"] = b.relative_of(r.files.urdf);
  d["side"] = b.relative_of(r.files.side);
  d["srdf"] = b.relative_of(r.files.srdf);
  d["tool"] = b.relative_of(r.files.tool);
  d["payload"] = r.payload.declared() ? payload_values(r.payload) : std::vector<double>{};
  return d;
}

std::shared_ptr<RobotModel> robot_from_state(const py::dict& d) {
  check_format(d, "Robot");
  const FileBundle b = bundle_from(d);
  const auto payload_values = py::cast<std::vector<double>>(d["payload"]);
  const Payload payload = payload_values.empty() ? Payload{} : payload_from_values(payload_values, "", "payload");
  const std::string folder = materialize(b);
  // Every file named explicitly: the side file's own `srdf:` and `tool:` resolved to these same files.
  const RobotFiles files{in_folder(folder, py::cast<std::string>(d["urdf"])),
                         in_folder(folder, py::cast<std::string>(d["side"])),
                         in_folder(folder, py::cast<std::string>(d["srdf"])),
                         in_folder(folder, py::cast<std::string>(d["tool"]))};
  py::gil_scoped_release release;
  return std::make_shared<RobotModel>(RobotModel::load(files, payload));
}

py::dict scene_state(const Scene& s) {
  const FileBundle b = bundle_files(scene_files(s), "Scene");
  py::dict d;
  d["format"] = kModelPickleFormat;
  d["files"] = bundle_dict(b);
  d["scene"] = b.relative_of(s.file);
  return d;
}

std::shared_ptr<Scene> scene_from_state(const py::dict& d) {
  check_format(d, "Scene");
  const FileBundle b = bundle_from(d);
  const std::string folder = materialize(b);
  const std::string file = in_folder(folder, py::cast<std::string>(d["scene"]));
  auto scene = std::make_shared<Scene>([&] {
    py::gil_scoped_release release;
    return Scene::load(file);
  }());
  // A file the scene names by absolute path is read from this machine, not from the pickle: it must be the
  // same file (else this would silently be another scene).
  std::map<std::string, std::string> bundled;  // file name -> bytes' hash, by its name in the bundle
  for (const BundledFile& f : b.files) bundled[f.relative] = content_hash(f.bytes);
  for (const std::string& f : scene_files(*scene)) {
    if (f.empty() || inside(f, folder)) continue;
    const std::string hash = [&] {
      try {
        return file_content_hash(f);
      } catch (const InputError&) {
        return std::string();
      }
    }();
    bool same = false;
    for (const auto& [name, h] : bundled) same = same || h == hash;
    if (!same)
      throw_input_error(f, "", "the unpickled scene names this file by absolute path, and it is not the file "
                               "the Scene was pickled with (missing or different here)");
  }
  return scene;
}

namespace {

// Relative file names in scene text resolved against base_dir, so that they do not point into the private
// folder the text is written to.
void absolutize(YAML::Node node, const fs::path& base_dir) {
  if (!node || !node.IsScalar()) return;
  const fs::path p(node.as<std::string>());
  if (!p.empty() && p.is_relative()) node = (base_dir / p).lexically_normal().string();
}

}  // namespace

std::shared_ptr<Scene> scene_from_yaml(const std::string& text, const std::string& base_dir) {
  const std::string label = "Scene.from_yaml";
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw_input_error(label, "", std::string("not YAML: ") + e.what());
  }
  const fs::path base = fs::absolute(base_dir.empty() ? fs::current_path() : fs::path(base_dir));
  if (root.IsMap()) {
    if (root["robot"] && root["robot"].IsMap())
      for (const char* key : {"urdf", "side", "srdf", "tool"}) absolutize(root["robot"][key], base);
    if (root["obstacles"] && root["obstacles"].IsSequence())
      for (YAML::Node o : root["obstacles"])
        if (o.IsMap()) absolutize(o["file"], base);
  }
  YAML::Emitter out;
  out << root;
  FileBundle b;
  b.files.push_back(BundledFile{"scene.yaml", std::string(out.c_str()) + "\n", ""});
  const std::string folder = materialize(b);
  const std::string file = (fs::path(folder) / "scene.yaml").string();
  try {
    py::gil_scoped_release release;
    return std::make_shared<Scene>(Scene::load(file));
  } catch (const InputError& e) {
    // The private file's path means nothing to the caller.
    std::string m = e.what();
    for (std::size_t at = m.find(file); at != std::string::npos; at = m.find(file, at + label.size()))
      m.replace(at, file.size(), label);
    throw InputError(m);
  }
}

}  // namespace knotspan::python
