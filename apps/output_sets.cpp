#include "output_sets.hpp"

#include <cctype>
#include <filesystem>

#include "sim/plant_study.hpp"
#include "sim/renderer.hpp"
#include "sim/report_writers.hpp"
#include "sim/run_page.hpp"

namespace knotspan::cli {

namespace {

// The names kFrameFilePattern ("frame_%05d.png") gives.
bool is_frame_name(const std::string& name) {
  if (name.size() != 15 || name.compare(0, 6, "frame_") != 0 || name.compare(11, 4, ".png") != 0) return false;
  for (int i = 6; i < 11; ++i)
    if (!std::isdigit(static_cast<unsigned char>(name[i]))) return false;
  return true;
}

}  // namespace

std::vector<std::string> verification_files() {
  return {kModelXmlFile, kVerifyJsonFile, kVerifyCsvFile, kVerifyPlotFile, kReportPageFile};
}

std::vector<std::string> video_files(const std::string& dir) {
  std::vector<std::string> names = {RenderOptions{}.video_name};
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (is_frame_name(name)) names.push_back(name);
  }
  return names;
}

std::vector<std::string> files_of_the_older_trajectory(const std::string& dir) {
  std::vector<std::string> names = verification_files();
  for (const std::string& n : video_files(dir)) names.push_back(n);
  for (const char* n : {kPlantJsonFile, kPlantCsvFile}) names.push_back(n);
  return names;
}

}  // namespace knotspan::cli
