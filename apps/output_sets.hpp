#pragma once
// The files of an output folder by what they describe, so that a run removes the older ones that would no
// longer match its own (OutputFolder::commit's `replaces`): a new trajectory makes the folder's verification
// and video stale; a new verification, the older verification's files it does not rewrite (verify.png after
// --no-plot); a new video, the older video and frames.
#include <string>
#include <vector>

namespace knotspan::cli {

// model.xml, verify.json, verify.csv, verify.png, report.html
std::vector<std::string> verification_files();
// video.mp4 and the frame_NNNNN.png files in `dir`
std::vector<std::string> video_files(const std::string& dir);
// Everything above and a plant study's plant.json and plant.csv: what a new trajectory.json leaves without a
// meaning.
std::vector<std::string> files_of_the_older_trajectory(const std::string& dir);

}  // namespace knotspan::cli
