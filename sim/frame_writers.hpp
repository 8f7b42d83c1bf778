#pragma once
// Where rendered frames go: an H.264 MP4 through an ffmpeg pipe, or numbered PNG files.
// Frames are tightly packed RGB24, top row first.
#include <cstdio>
#include <string>
#include <vector>

namespace knotspan {

// Streams frames to `ffmpeg -f rawvideo ... -c:v libx264 -pix_fmt yuv420p`. Width and height must be even
// (yuv420p). Throws SimError if ffmpeg is not on PATH or exits with an error.
class Mp4Writer {
 public:
  Mp4Writer(const std::string& path, int width, int height, double fps);
  ~Mp4Writer();  // closes the pipe if close() was not called (errors ignored)
  Mp4Writer(const Mp4Writer&) = delete;
  Mp4Writer& operator=(const Mp4Writer&) = delete;
  void write(const std::vector<unsigned char>& rgb);
  void close();  // waits for ffmpeg; throws SimError on failure

 private:
  std::string path_;
  std::size_t frame_bytes_;
  FILE* pipe_ = nullptr;
};

// Writes one RGB24 image as an 8-bit PNG. Throws SimError.
void write_png(const std::string& path, const std::vector<unsigned char>& rgb, int width, int height);

}  // namespace knotspan
