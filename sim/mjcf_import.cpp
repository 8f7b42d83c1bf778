#include "sim/mjcf_import.hpp"

#include <mujoco/mujoco.h>
#include <tinyxml2.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>

#include "planner/io/atomic_file.hpp"
#include "planner/io/interrupt_cleanup.hpp"
#include "sim/sim_error.hpp"

namespace knotspan {
namespace {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};

std::string numbers(const double* v, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += (i ? " " : "") + format_number(v[i]);
  return out;
}

void restore_precision(const mjModel* m, tinyxml2::XMLElement* element) {
  const std::string tag = element->Name();
  const char* name = element->Attribute("name");
  if (tag == "body" && name) {
    const int id = mj_name2id(m, mjOBJ_BODY, name);
    if (id >= 0) {
      element->SetAttribute("pos", numbers(m->body_pos + 3 * id, 3).c_str());
      element->SetAttribute("quat", numbers(m->body_quat + 4 * id, 4).c_str());
      if (auto* inertial = element->FirstChildElement("inertial")) {
        inertial->SetAttribute("pos", numbers(m->body_ipos + 3 * id, 3).c_str());
        inertial->SetAttribute("quat", numbers(m->body_iquat + 4 * id, 4).c_str());
        inertial->SetAttribute("mass", format_number(m->body_mass[id]).c_str());
        inertial->SetAttribute("diaginertia", numbers(m->body_inertia + 3 * id, 3).c_str());
      }
    }
  } else if (tag == "joint" && name) {
    const int id = mj_name2id(m, mjOBJ_JOINT, name);
    if (id >= 0) {
      element->SetAttribute("pos", numbers(m->jnt_pos + 3 * id, 3).c_str());
      element->SetAttribute("axis", numbers(m->jnt_axis + 3 * id, 3).c_str());
      if (m->jnt_limited[id]) element->SetAttribute("range", numbers(m->jnt_range + 2 * id, 2).c_str());
    }
  }
  for (auto* child = element->FirstChildElement(); child; child = child->NextSiblingElement())
    restore_precision(m, child);
}

std::string temp_xml_path() {
  static std::atomic<int> counter{0};
  return (std::filesystem::temp_directory_path() /
          ("knotspan_import_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".xml"))
      .string();
}

// Removes the file when the import is done, however it ends (an interrupt too).
struct TempFile {
  explicit TempFile(std::string p) : path(std::move(p)), cleanup(InterruptCleanup::remove_file(path)) {}
  std::string path;
  InterruptCleanup cleanup;
  ~TempFile() {
    std::error_code ignored;
    std::filesystem::remove(path, ignored);
  }
};

// The URDF text with the compiler options the sim needs, whatever the URDF's own <mujoco> element says:
// static links stay bodies (the collision shapes and the TCP site hang on them by link name), visuals stay
// (they are what the renderer shows), no inertia is invented for massless frames (the planner has none),
// and angles are radians as in URDF. Meshes stay where the URDF's folder puts them, since the copy is read
// from the temporary folder.
std::string with_sim_compiler_options(const std::string& urdf_path) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(urdf_path.c_str()) != tinyxml2::XML_SUCCESS)
    throw SimError("MuJoCo cannot import " + urdf_path + ": " + doc.ErrorStr());
  tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw SimError("MuJoCo cannot import " + urdf_path + ": no <robot> element");
  tinyxml2::XMLElement* mujoco = robot->FirstChildElement("mujoco");
  if (!mujoco) mujoco = robot->InsertNewChildElement("mujoco");
  tinyxml2::XMLElement* compiler = mujoco->FirstChildElement("compiler");
  if (!compiler) compiler = mujoco->InsertNewChildElement("compiler");
  compiler->SetAttribute("angle", "radian");
  compiler->SetAttribute("fusestatic", "false");
  compiler->SetAttribute("discardvisual", "false");
  compiler->SetAttribute("inertiafromgeom", "false");
  compiler->SetAttribute("strippath", "false");
  const std::filesystem::path folder = std::filesystem::absolute(urdf_path).parent_path();
  const char* meshdir = compiler->Attribute("meshdir");
  const std::filesystem::path mesh_folder = meshdir && std::filesystem::path(meshdir).is_absolute()
                                                ? std::filesystem::path(meshdir)
                                                : folder / (meshdir ? meshdir : "");
  compiler->SetAttribute("meshdir", mesh_folder.lexically_normal().string().c_str());
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

}  // namespace

std::mutex& mujoco_compiler_mutex() {
  static std::mutex m;
  return m;
}

std::string format_number(double v) {
  char buffer[40];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof(buffer), "%.*g", digits, v);
    if (std::strtod(buffer, nullptr) == v) break;
  }
  return buffer;
}

std::string import_urdf_as_mjcf(const std::string& urdf_path) {
  install_mujoco_handlers();
  std::string text;
  std::unique_ptr<mjModel, ModelDeleter> model;
  {
    std::lock_guard<std::mutex> lock(mujoco_compiler_mutex());
    char error[1000] = "";
    TempFile copy(temp_xml_path());
    // A scratch folder that cannot take it is the environment (OutputError), not a bad robot.
    write_file_atomically(copy.path, with_sim_compiler_options(urdf_path));
    model.reset(mj_loadXML(copy.path.c_str(), nullptr, error, sizeof(error)));
    if (!model) throw SimError("MuJoCo cannot import " + urdf_path + ": " + error);
    const TempFile saved_copy(temp_xml_path());
    const int saved = mj_saveLastXML(saved_copy.path.c_str(), model.get(), error, sizeof(error));
    std::ifstream in(saved_copy.path);
    std::stringstream buffer;
    buffer << in.rdbuf();
    text = buffer.str();
    if (!saved || text.empty()) throw SimError("MuJoCo cannot write the MJCF of " + urdf_path + ": " + error);
  }
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str()) != tinyxml2::XML_SUCCESS)
    throw SimError("MuJoCo wrote unreadable MJCF for " + urdf_path + ": " + doc.ErrorStr());
  tinyxml2::XMLElement* root = doc.FirstChildElement("mujoco");
  if (!root || !root->FirstChildElement("worldbody"))
    throw SimError("MuJoCo's MJCF for " + urdf_path + " has no <worldbody>");
  restore_precision(model.get(), root->FirstChildElement("worldbody"));
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

}  // namespace knotspan
