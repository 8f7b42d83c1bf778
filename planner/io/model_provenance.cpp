#include "planner/io/model_provenance.hpp"

#include <filesystem>

#include "planner/util/content_hash.hpp"

namespace knotspan {

RecordedFile recorded_file(const std::string& path) {
  if (path.empty()) return {};
  return {std::filesystem::absolute(path).lexically_normal().string(), file_content_hash(path)};
}

ModelProvenance provenance_of(const RobotFiles& f, const std::string& scene_file) {
  ModelProvenance p;
  p.recorded = true;
  p.urdf = recorded_file(f.urdf);
  p.side = recorded_file(f.side);
  p.srdf = recorded_file(f.srdf);
  p.scene = recorded_file(scene_file);
  return p;
}

}  // namespace knotspan
