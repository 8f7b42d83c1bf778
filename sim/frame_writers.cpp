#include "sim/frame_writers.hpp"

#include <png.h>

#include <cctype>
#include <cstdio>

#include "sim/sim_error.hpp"

namespace knotspan {

namespace {

// libpng reports errors by longjmp: nothing with a destructor may live in this frame.
bool encode_png(std::string* out, const unsigned char* rgb, int width, int height) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(
      png, out,
      [](png_structp p, png_bytep data, png_size_t size) {
        static_cast<std::string*>(png_get_io_ptr(p))->append(reinterpret_cast<const char*>(data), size);
      },
      nullptr);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int row = 0; row < height; ++row)
    png_write_row(png, const_cast<png_bytep>(rgb + static_cast<std::size_t>(row) * width * 3));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

bool is_mp4_name(const std::string& path) {
  const std::size_t dot = path.rfind('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".mp4" || ext == ".m4v" || ext == ".mov";
}

}  // namespace

Mp4Writer::Mp4Writer(const StagedFile& file, int width, int height, double fps)
    : path_(file.path()), target_(file.temp_path()), frame_bytes_(static_cast<std::size_t>(width) * height * 3) {
  if (width % 2 || height % 2)
    throw SimError("video size must be even for yuv420p, got " + std::to_string(width) + "x" +
                   std::to_string(height));
  if (!program_on_path("ffmpeg")) throw SimError("cannot write " + path_ + ": ffmpeg not found on PATH");
  char rate[32];
  std::snprintf(rate, sizeof(rate), "%.6g", fps);
  // The temporary keeps the final name's extension, from which ffmpeg picks the container.
  const std::string& target = target_;
  ffmpeg_ = std::make_unique<PipedProgram>(std::vector<std::string>{
      "ffmpeg", "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgb24", "-s",
      std::to_string(width) + "x" + std::to_string(height), "-framerate", rate, "-i", "-", "-c:v", "libx264",
      "-preset", "veryfast", "-crf", "20", "-pix_fmt", "yuv420p", "-movflags", "+faststart",
      target[0] == '-' ? "./" + target : target});
}

Mp4Writer::~Mp4Writer() = default;

std::string mp4_defect(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return "cannot be read back";
  bool ftyp = false, moov = false, mdat = false;
  std::string defect;
  for (;;) {
    unsigned char header[16];
    const std::size_t got = std::fread(header, 1, 8, f);
    if (got == 0 && std::feof(f)) break;
    if (got != 8) {
      defect = "ends inside a box header";
      break;
    }
    unsigned long long size = (0ULL + header[0]) << 24 | header[1] << 16 | header[2] << 8 | header[3];
    const std::string type(reinterpret_cast<const char*>(header + 4), 4);
    long header_bytes = 8;
    if (size == 1) {  // 64-bit size follows
      if (std::fread(header + 8, 1, 8, f) != 8) {
        defect = "ends inside a box header";
        break;
      }
      size = 0;
      for (int i = 8; i < 16; ++i) size = size << 8 | header[i];
      header_bytes = 16;
    }
    ftyp = ftyp || type == "ftyp";
    moov = moov || type == "moov";
    mdat = mdat || type == "mdat";
    if (size == 0) break;  // to the end of the file
    if (size < static_cast<unsigned long long>(header_bytes) ||
        std::fseek(f, static_cast<long>(size) - header_bytes, SEEK_CUR) != 0) {
      defect = "has a malformed box";
      break;
    }
    const long here = std::ftell(f);
    std::fseek(f, 0, SEEK_END);
    if (std::ftell(f) < here) {
      defect = "ends inside its '" + type + "' box (truncated)";
      break;
    }
    std::fseek(f, here, SEEK_SET);
  }
  std::fclose(f);
  if (defect.empty() && !(ftyp && moov && mdat)) defect = "lacks a moov, ftyp or mdat box (truncated)";
  return defect;
}

void Mp4Writer::wait_for_ffmpeg(const char* what, bool failed) {
  const PipedProgram::Result r = ffmpeg_->finish();
  ffmpeg_.reset();
  // With -loglevel error, anything ffmpeg says is an error, whatever its exit status.
  if (r.ok() && r.error_text.empty() && !failed) {
    const std::string defect = is_mp4_name(target_) ? mp4_defect(target_) : "";
    if (defect.empty()) return;
    throw OutputError("cannot write " + path_ + ": ffmpeg reported success, but the file " + defect);
  }
  // Its messages name the temporary; the reader knows the file by its final name.
  std::string text = r.error_text;
  for (std::size_t at; (at = text.find(target_)) != std::string::npos;) text.replace(at, target_.size(), path_);
  throw OutputError("cannot write " + path_ + ": ffmpeg " + what +
                    (r.exit_status > 0    ? " (exit status " + std::to_string(r.exit_status) + ")"
                     : r.exit_status < 0 ? std::string(" (killed by a signal)")
                                          : std::string()) +
                    (text.empty() ? std::string() : ": " + text));
}

void Mp4Writer::write(const std::vector<unsigned char>& rgb) {
  if (rgb.size() != frame_bytes_) throw SimError("frame size does not match the video size");
  if (!ffmpeg_) throw SimError("cannot write " + path_ + ": the video is closed");
  if (!ffmpeg_->write(rgb.data(), rgb.size())) wait_for_ffmpeg("stopped accepting frames", true);
}

void Mp4Writer::close() {
  if (!ffmpeg_) return;
  wait_for_ffmpeg("failed", false);
}

std::string png_bytes(const std::vector<unsigned char>& rgb, int width, int height) {
  if (rgb.size() != static_cast<std::size_t>(width) * height * 3)
    throw SimError("PNG image size does not match its pixels");
  std::string bytes;
  if (!encode_png(&bytes, rgb.data(), width, height)) throw SimError("libpng failed encoding a frame");
  return bytes;
}

void write_png(const std::string& path, const std::vector<unsigned char>& rgb, int width, int height) {
  write_file_atomically(path, png_bytes(rgb, width, height));
}

}  // namespace knotspan
