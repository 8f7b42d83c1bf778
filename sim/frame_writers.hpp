#pragma once
// Where rendered frames go: an H.264 MP4 through ffmpeg, or PNG images. Frames are tightly packed RGB24, top
// row first. Both write into staged files (planner/io/atomic_file.hpp), which the caller commits.
#include <memory>
#include <string>
#include <vector>

#include "planner/io/atomic_file.hpp"
#include "sim/piped_program.hpp"

namespace knotspan {

// Streams frames to `ffmpeg -f rawvideo ... -c:v libx264 -pix_fmt yuv420p <file's temporary>`. Width and
// height must be even (yuv420p). Throws SimError if ffmpeg is not on PATH or cannot start; OutputError
// naming the file and ffmpeg's own message when it fails (a full disk, a file size limit), which close()
// decides from its exit status, its messages and, for an MP4, the file's box structure.
class Mp4Writer {
 public:
  Mp4Writer(const StagedFile& file, int width, int height, double fps);
  ~Mp4Writer();  // not closed: ffmpeg is killed
  Mp4Writer(const Mp4Writer&) = delete;
  Mp4Writer& operator=(const Mp4Writer&) = delete;
  void write(const std::vector<unsigned char>& rgb);
  void close();  // waits for ffmpeg; OutputError on failure

 private:
  // OutputError saying `what` went wrong, with ffmpeg's message, unless it succeeded and `failed` is false.
  void wait_for_ffmpeg(const char* what, bool failed);
  std::string path_, target_;  // the final name, for messages, and the file ffmpeg writes
  std::size_t frame_bytes_;
  std::unique_ptr<PipedProgram> ffmpeg_;
};

// What is wrong with an MP4 file, or "" when it is whole: its top-level boxes (size, type) must tile it
// exactly and hold ftyp, moov and mdat. ffmpeg 5 exits 0 after "Error writing trailer ...: No space left on
// device", so its status alone does not prove the file.
std::string mp4_defect(const std::string& path);

// One RGB24 image as the bytes of an 8-bit PNG file. Throws SimError.
std::string png_bytes(const std::vector<unsigned char>& rgb, int width, int height);
// png_bytes written atomically to `path`. SimError, OutputError.
void write_png(const std::string& path, const std::vector<unsigned char>& rgb, int width, int height);

}  // namespace knotspan
