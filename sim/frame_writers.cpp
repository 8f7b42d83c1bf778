#include "sim/frame_writers.hpp"

#include <png.h>
#include <signal.h>

#include <cstdlib>

#include "sim/sim_error.hpp"

namespace knotspan {
namespace {

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// A dead ffmpeg must surface as a failed write, not as SIGPIPE killing the process.
void ignore_sigpipe() {
  struct sigaction action {};
  sigaction(SIGPIPE, nullptr, &action);
  if (action.sa_handler == SIG_DFL) {
    action.sa_handler = SIG_IGN;
    sigaction(SIGPIPE, &action, nullptr);
  }
}

}  // namespace

Mp4Writer::Mp4Writer(const std::string& path, int width, int height, double fps)
    : path_(path), frame_bytes_(static_cast<std::size_t>(width) * height * 3) {
  if (width % 2 || height % 2)
    throw SimError("video size must be even for yuv420p, got " + std::to_string(width) + "x" +
                   std::to_string(height));
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0)
    throw SimError("cannot write " + path + ": ffmpeg not found on PATH");
  ignore_sigpipe();
  char rate[32];
  std::snprintf(rate, sizeof(rate), "%.6g", fps);
  const std::string command =
      "ffmpeg -y -loglevel error -f rawvideo -pix_fmt rgb24 -s " + std::to_string(width) + "x" +
      std::to_string(height) + " -framerate " + rate +
      " -i - -c:v libx264 -preset veryfast -crf 20 -pix_fmt yuv420p -movflags +faststart " +
      shell_quote(path);
  pipe_ = popen(command.c_str(), "w");
  if (!pipe_) throw SimError("cannot start ffmpeg for " + path);
}

Mp4Writer::~Mp4Writer() {
  if (pipe_) pclose(pipe_);
}

void Mp4Writer::write(const std::vector<unsigned char>& rgb) {
  if (rgb.size() != frame_bytes_) throw SimError("frame size does not match the video size");
  if (std::fwrite(rgb.data(), 1, rgb.size(), pipe_) != rgb.size())
    throw SimError("ffmpeg stopped accepting frames for " + path_);
}

void Mp4Writer::close() {
  FILE* pipe = pipe_;
  pipe_ = nullptr;
  if (pipe && pclose(pipe) != 0) throw SimError("ffmpeg failed to encode " + path_);
}

void write_png(const std::string& path, const std::vector<unsigned char>& rgb, int width, int height) {
  FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) throw SimError("cannot write " + path);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  // libpng reports errors by longjmp; nothing with a destructor lives in this frame.
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(file);
    throw SimError("libpng failed writing " + path);
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int row = 0; row < height; ++row)
    png_write_row(png, const_cast<png_bytep>(rgb.data() + static_cast<std::size_t>(row) * width * 3));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(file);
}

}  // namespace knotspan
