#include "sim/plant_set.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include "planner/formats/file_formats.hpp"
#include "planner/util/errors.hpp"
#include "planner/util/number_text.hpp"
#include "planner/util/yaml_reader.hpp"

namespace knotspan {
namespace {

// The keys in the order reports list them; `range`: an interval may be given, else one number.
struct Key {
  const char* name;
  bool range;
};
constexpr Key kKeys[] = {{"payload", true},  {"com", false},      {"inertia", false},
                         {"viscous", true},  {"coulomb", true},   {"armature", true},
                         {"delay", true},    {"noise", false}};

const Key* find_key(const std::string& name) {
  for (const Key& k : kKeys)
    if (name == k.name) return &k;
  return nullptr;
}

std::string key_list() {
  std::string s;
  for (const Key& k : kKeys) s += std::string(s.empty() ? "" : ", ") + k.name;
  return s;
}

double number_or_fail(const std::string& cell, const std::string& field, const std::string& key) {
  char* end = nullptr;
  const double x = std::strtod(cell.c_str(), &end);
  if (cell.empty() || end != cell.c_str() + cell.size() || !std::isfinite(x))
    throw_input_error("", field, key + ": '" + cell + "' is not a finite number");
  return x;
}

void assign(PlantSet& s, const std::string& key, const Interval& v) {
  if (key == "payload") {
    s.payload_kg = v;
    s.payload_given = true;
  } else if (key == "com") {
    s.com_m = v.hi;
  } else if (key == "inertia") {
    s.inertia = v.hi;
  } else if (key == "viscous") {
    s.viscous_nms = v;
  } else if (key == "coulomb") {
    s.coulomb_nm = v;
  } else if (key == "armature") {
    s.armature_kgm2 = v;
  } else if (key == "delay") {
    s.delay_ms = v;
  } else {
    s.noise_rad = v.hi;
  }
}

void check_interval(const Interval& v, double max, const std::string& file, const std::string& field,
                    const std::string& key, const std::string& unit) {
  if (!(std::isfinite(v.lo) && std::isfinite(v.hi) && v.lo >= 0.0 && v.lo <= v.hi))
    throw_input_error(file, field,
                      key + " " + (v.lo == v.hi ? number_text(v.lo) : number_text(v.lo) + ".." + number_text(v.hi)) +
                          " must be finite, >= 0 and low..high");
  if (v.hi > max)
    throw_input_error(file, field,
                      key + " " + number_text(v.hi) + " " + unit + " is above the largest supported " +
                          number_text(max) + " " + unit);
}

std::string interval_text(const Interval& v, const std::string& unit) {
  return (v.varies() ? number_text(v.lo) + ".." + number_text(v.hi) : number_text(v.lo)) + " " + unit;
}

}  // namespace

PlantSet parse_plant_set(const std::string& spec, const std::string& field) {
  if (spec.empty()) throw_input_error("", field, "is empty (expected key=VALUE[,key=VALUE...]; keys " + key_list() + ")");
  PlantSet s;
  std::map<std::string, bool> seen;
  std::stringstream ss(spec);
  for (std::string item; std::getline(ss, item, ',');) {
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw_input_error("", field, "'" + item + "' is not key=VALUE (keys " + key_list() + ")");
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    const Key* k = find_key(key);
    if (!k) throw_input_error("", field, "unknown key '" + key + "' (keys " + key_list() + ")");
    if (seen[key]) throw_input_error("", field, "key '" + key + "' is given twice");
    seen[key] = true;
    Interval v;
    const auto dots = value.find("..");
    if (dots != std::string::npos) {
      if (!k->range) throw_input_error("", field, key + " takes one number, not a range (" + value + ")");
      v.lo = number_or_fail(value.substr(0, dots), field, key);
      v.hi = number_or_fail(value.substr(dots + 2), field, key);
    } else {
      v.lo = v.hi = number_or_fail(value, field, key);
    }
    assign(s, key, v);
  }
  if (!spec.empty() && spec.back() == ',') throw_input_error("", field, "'" + spec + "' ends in a comma");
  s.source = spec;
  check_plant_set(s, "", field);
  return s;
}

PlantSet read_plant_set(const std::string& file) {
  const YamlField root = YamlField::load_file(file, formats::plant_set());
  PlantSet s;
  for (const Key& k : kKeys) {
    if (!root.has(k.name)) continue;
    const YamlField f = root[k.name];
    Interval v;
    if (f.is_sequence()) {
      if (!k.range) f.fail("takes one number, not [lo, hi]");
      const std::vector<double> x = f.as_numbers();
      if (x.size() != 2) f.fail("expected [lo, hi], got " + std::to_string(x.size()) + " numbers");
      v = {x[0], x[1]};
    } else {
      v.lo = v.hi = f.as_number();
    }
    assign(s, k.name, v);
  }
  s.source = file;
  check_plant_set(s, file, "plant set");
  return s;
}

PlantSet plant_set_argument(const std::string& text, const std::string& field) {
  std::error_code ec;
  if (text.find('=') == std::string::npos && std::filesystem::exists(text, ec)) return read_plant_set(text);
  if (text.find('=') == std::string::npos)
    throw_input_error("", field, "'" + text + "' is neither a file nor key=VALUE[,...] (keys " + key_list() + ")");
  return parse_plant_set(text, field);
}

void check_plant_set(const PlantSet& s, const std::string& file, const std::string& field) {
  check_interval(s.payload_kg, kMaxPlantPayload_kg, file, field, "payload", "kg");
  check_interval(s.viscous_nms, 1e4, file, field, "viscous", "N m s/rad");
  check_interval(s.coulomb_nm, 1e4, file, field, "coulomb", "N m");
  check_interval(s.armature_kgm2, 1e3, file, field, "armature", "kg m^2");
  check_interval(s.delay_ms, kMaxPlantDelay_ms, file, field, "delay", "ms");
  check_interval({s.com_m, s.com_m}, 1.0, file, field, "com", "m");
  check_interval({s.inertia, s.inertia}, 0.9, file, field, "inertia", "(a fraction)");
  check_interval({s.noise_rad, s.noise_rad}, 0.1, file, field, "noise", "rad");
  const std::size_t axes = varying_axes(s).size();
  if (std::ldexp(1.0, static_cast<int>(axes)) > kMaxPlantCorners)
    throw_input_error(file, field,
                      std::to_string(axes) + " varying axes give " + number_text(std::ldexp(1.0, int(axes))) +
                          " corners, above the largest supported " + std::to_string(kMaxPlantCorners) +
                          " (kMaxPlantCorners): fix some of them to one number");
}

PlantSet scaled(const PlantSet& s, double k) {
  PlantSet o = s;
  auto times = [k](Interval v) { return Interval{v.lo * k, v.hi * k}; };
  o.payload_kg = times(s.payload_kg);
  o.com_m = s.com_m * k;
  o.inertia = s.inertia * k;
  o.viscous_nms = times(s.viscous_nms);
  o.coulomb_nm = times(s.coulomb_nm);
  o.armature_kgm2 = times(s.armature_kgm2);
  o.delay_ms = times(s.delay_ms);
  o.noise_rad = s.noise_rad * k;
  return o;
}

std::vector<std::string> varying_axes(const PlantSet& s) {
  std::vector<std::string> a;
  if (s.payload_kg.varies()) a.push_back("payload");
  if (s.com_m > 0.0)
    for (const char* c : {"com_x", "com_y", "com_z"}) a.push_back(c);
  if (s.inertia > 0.0) a.push_back("inertia");
  if (s.viscous_nms.varies()) a.push_back("viscous");
  if (s.coulomb_nm.varies()) a.push_back("coulomb");
  if (s.armature_kgm2.varies()) a.push_back("armature");
  if (s.delay_ms.varies()) a.push_back("delay");
  return a;
}

std::string plant_set_text(const PlantSet& s) {
  std::vector<std::string> parts;
  parts.push_back(s.payload_given ? "payload " + interval_text(s.payload_kg, "kg") : "payload as declared");
  if (s.com_m > 0.0) parts.push_back("com +-" + number_text(s.com_m) + " m");
  if (s.inertia > 0.0) parts.push_back("link mass and inertia +-" + number_text(100.0 * s.inertia) + " %");
  if (s.viscous_nms.hi > 0.0) parts.push_back("viscous " + interval_text(s.viscous_nms, "N m s/rad"));
  if (s.coulomb_nm.hi > 0.0) parts.push_back("coulomb " + interval_text(s.coulomb_nm, "N m"));
  if (s.armature_kgm2.hi > 0.0) parts.push_back("armature " + interval_text(s.armature_kgm2, "kg m^2"));
  if (s.delay_ms.hi > 0.0) parts.push_back("delay " + interval_text(s.delay_ms, "ms"));
  if (s.noise_rad > 0.0) parts.push_back("encoder noise " + number_text(s.noise_rad) + " rad");
  std::string t;
  for (const std::string& p : parts) t += (t.empty() ? "" : ", ") + p;
  return t;
}

}  // namespace knotspan
