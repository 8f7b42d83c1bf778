// PLY and PCD point clouds, our own small readers (the formats' headers are plain text; PCL is not wanted
// for two header parsers). Both describe each point as a list of typed scalars; only x, y and z are kept.
#include "planner/scene/point_cloud_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "planner/scene/scene_bounds.hpp"
#include "planner/util/errors.hpp"

namespace knotspan {
namespace {

// A scalar's encoding: 'i' signed, 'u' unsigned, 'f' floating point, and its size in bytes.
struct Scalar {
  char kind = 'f';
  int size = 4;
};

struct Property {
  std::string name;
  Scalar type;
  bool list = false;
  Scalar count_type;  // list only
  int count = 1;      // PCD's COUNT: scalars per point for this field
};

class Reader {
 public:
  Reader(const std::string& path, const std::string& file, const std::string& field)
      : path_(path), file_(file), field_(field), in_(path, std::ios::binary) {}
  [[noreturn]] void fail(const std::string& what) const {
    throw_input_error(file_, field_, "point cloud '" + path_ + "' " + what);
  }
  std::istream& in() { return in_; }

  // One header line without its line ending; false at the end of the file.
  bool line(std::string& out) {
    if (!std::getline(in_, out)) return false;
    if (!out.empty() && out.back() == '\r') out.pop_back();
    return true;
  }

  // One binary scalar as a double.
  double binary(const Scalar& s, bool big_endian) {
    unsigned char b[8];
    if (!in_.read(reinterpret_cast<char*>(b), s.size)) fail("ends before its last point");
    if (big_endian) std::reverse(b, b + s.size);  // every machine this builds on is little-endian
    switch (s.kind) {
      case 'f':
        if (s.size == 4) {
          float f;
          std::memcpy(&f, b, 4);
          return f;
        } else {
          double d;
          std::memcpy(&d, b, 8);
          return d;
        }
      case 'i': {
        std::int64_t v = 0;
        std::memcpy(&v, b, s.size);
        const int shift = 64 - 8 * s.size;  // sign-extend
        return static_cast<double>(static_cast<std::int64_t>(static_cast<std::uint64_t>(v) << shift) >> shift);
      }
      default: {
        std::uint64_t v = 0;
        std::memcpy(&v, b, s.size);
        return static_cast<double>(v);
      }
    }
  }

  // One ascii scalar.
  double ascii() {
    std::string token;
    if (!(in_ >> token)) fail("ends before its last point");
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0') fail("has a value that is not a number: '" + token + "'");
    return v;
  }

 private:
  std::string path_, file_, field_;
  std::ifstream in_;
};

std::vector<std::string> words(const std::string& line) {
  std::istringstream s(line);
  std::vector<std::string> w;
  for (std::string t; s >> t;) w.push_back(t);
  return w;
}

long long count_of(Reader& r, const std::string& text, const char* what) {
  char* end = nullptr;
  const long long n = std::strtoll(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0' || n < 0) r.fail(std::string("has a bad ") + what + " '" + text + "'");
  return n;
}

bool ply_scalar(const std::string& name, Scalar& s) {
  static const struct {
    const char* name;
    Scalar s;
  } kTypes[] = {{"char", {'i', 1}},   {"int8", {'i', 1}},    {"uchar", {'u', 1}},   {"uint8", {'u', 1}},
                {"short", {'i', 2}},  {"int16", {'i', 2}},   {"ushort", {'u', 2}},  {"uint16", {'u', 2}},
                {"int", {'i', 4}},    {"int32", {'i', 4}},   {"uint", {'u', 4}},    {"uint32", {'u', 4}},
                {"float", {'f', 4}},  {"float32", {'f', 4}}, {"double", {'f', 8}},  {"float64", {'f', 8}}};
  for (const auto& t : kTypes)
    if (name == t.name) {
      s = t.s;
      return true;
    }
  return false;
}

void keep(std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& p) {
  if (p.allFinite()) points.push_back(p);
}

constexpr long long kMaxReserve =
    kMaxCloudPoints;  // a header's count is not trusted with memory before the data

// The header's point count, before any data is read.
void check_count(Reader& r, long long n) {
  if (n > kMaxCloudPoints)
    r.fail("declares " + std::to_string(n) + " points, above the largest supported " +
           std::to_string(kMaxCloudPoints) + " (kMaxCloudPoints)");
}

std::vector<Eigen::Vector3d> read_ply(Reader& r) {
  std::string line;
  r.line(line);
  if (line != "ply") r.fail("is not a PLY file (its first line is not 'ply')");
  struct Element {
    std::string name;
    long long count = 0;
    std::vector<Property> properties;
  };
  std::vector<Element> elements;
  std::string format;
  bool ended = false;
  while (r.line(line)) {
    const std::vector<std::string> w = words(line);
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") {
      ended = true;
      break;
    }
    if (w[0] == "format") {
      if (w.size() != 3) r.fail("has a bad format line '" + line + "'");
      format = w[1];
    } else if (w[0] == "element") {
      if (w.size() != 3) r.fail("has a bad element line '" + line + "'");
      elements.push_back({w[1], count_of(r, w[2], "element count"), {}});
    } else if (w[0] == "property") {
      if (elements.empty()) r.fail("has a property before any element");
      Property p;
      if (w.size() == 5 && w[1] == "list") {
        p.list = true;
        p.name = w[4];
        if (!ply_scalar(w[2], p.count_type) || p.count_type.kind == 'f' || !ply_scalar(w[3], p.type))
          r.fail("has a bad list property '" + line + "'");
      } else if (w.size() == 3) {
        p.name = w[2];
        if (!ply_scalar(w[1], p.type)) r.fail("has an unknown property type '" + w[1] + "'");
      } else {
        r.fail("has a bad property line '" + line + "'");
      }
      elements.back().properties.push_back(p);
    } else {
      r.fail("has an unknown header line '" + line + "'");
    }
  }
  if (!ended) r.fail("has no end_header line");
  const bool ascii = format == "ascii";
  const bool big = format == "binary_big_endian";
  if (!ascii && !big && format != "binary_little_endian")
    r.fail("has format '" + format + "' (ascii, binary_little_endian or binary_big_endian)");
  const auto vertex = std::find_if(elements.begin(), elements.end(), [](const Element& e) { return e.name == "vertex"; });
  if (vertex == elements.end()) r.fail("has no vertex element");
  int xyz[3] = {-1, -1, -1};
  for (int k = 0; k < 3; ++k) {
    const char* name[] = {"x", "y", "z"};
    for (std::size_t i = 0; i < vertex->properties.size(); ++i)
      if (vertex->properties[i].name == name[k] && !vertex->properties[i].list) xyz[k] = static_cast<int>(i);
    if (xyz[k] < 0) r.fail(std::string("has no scalar vertex property ") + name[k]);
  }
  auto value = [&](const Scalar& s) { return ascii ? r.ascii() : r.binary(s, big); };
  check_count(r, vertex->count);
  std::vector<Eigen::Vector3d> points;
  for (auto e = elements.begin(); e <= vertex; ++e) {
    const bool is_vertex = e == vertex;
    if (is_vertex) points.reserve(std::min(e->count, kMaxReserve));
    std::vector<double> row(e->properties.size());
    for (long long n = 0; n < e->count; ++n) {
      for (std::size_t i = 0; i < e->properties.size(); ++i) {
        const Property& p = e->properties[i];
        if (!p.list) {
          row[i] = value(p.type);
          continue;
        }
        const double items = value(p.count_type);
        if (!(items >= 0.0 && items < 1e6)) r.fail("has a bad list length in element " + e->name);
        for (int k = 0; k < static_cast<int>(items); ++k) value(p.type);
      }
      if (is_vertex) keep(points, Eigen::Vector3d(row[xyz[0]], row[xyz[1]], row[xyz[2]]));
    }
  }
  return points;
}

std::vector<Eigen::Vector3d> read_pcd(Reader& r) {
  std::vector<Property> fields;
  std::vector<std::string> sizes, types, counts;
  long long width = -1, height = 1, declared = -1;
  std::string data, line;
  while (r.line(line)) {
    const std::vector<std::string> w = words(line);
    if (w.empty() || w[0][0] == '#') continue;
    const std::vector<std::string> rest(w.begin() + 1, w.end());
    if (w[0] == "VERSION" || w[0] == "VIEWPOINT") continue;
    if (w[0] == "FIELDS") {
      for (const std::string& n : rest) fields.push_back({n, {}, false, {}, 1});
    } else if (w[0] == "SIZE") {
      sizes = rest;
    } else if (w[0] == "TYPE") {
      types = rest;
    } else if (w[0] == "COUNT") {
      counts = rest;
    } else if (w[0] == "WIDTH" && rest.size() == 1) {
      width = count_of(r, rest[0], "WIDTH");
    } else if (w[0] == "HEIGHT" && rest.size() == 1) {
      height = count_of(r, rest[0], "HEIGHT");
    } else if (w[0] == "POINTS" && rest.size() == 1) {
      declared = count_of(r, rest[0], "POINTS");
    } else if (w[0] == "DATA" && rest.size() == 1) {
      data = rest[0];
      break;
    } else {
      r.fail("has an unknown or malformed header line '" + line + "'");
    }
  }
  if (data.empty()) r.fail("has no DATA line (is it a PCD file?)");
  if (fields.empty()) r.fail("has no FIELDS line");
  if (sizes.size() != fields.size() || types.size() != fields.size())
    r.fail("has SIZE and TYPE lines that do not match its FIELDS");
  if (!counts.empty() && counts.size() != fields.size()) r.fail("has a COUNT line that does not match its FIELDS");
  int xyz[3] = {-1, -1, -1};
  for (std::size_t i = 0; i < fields.size(); ++i) {
    Property& f = fields[i];
    const long long size = count_of(r, sizes[i], "SIZE");
    const std::string& t = types[i];
    const char kind = t == "F" ? 'f' : t == "I" ? 'i' : t == "U" ? 'u' : '?';
    if (kind == '?' || !(size == 1 || size == 2 || size == 4 || size == 8) || (kind == 'f' && size < 4))
      r.fail("has a field '" + f.name + "' of TYPE " + t + " SIZE " + sizes[i] + " (F 4/8, I or U 1/2/4/8)");
    f.type = {kind, static_cast<int>(size)};
    if (!counts.empty()) {
      const long long c = count_of(r, counts[i], "COUNT");
      if (c < 1 || c > 1 << 16) r.fail("has a bad COUNT '" + counts[i] + "'");
      f.count = static_cast<int>(c);
    }
    for (int k = 0; k < 3; ++k)
      if (f.name == std::string(1, "xyz"[k])) xyz[k] = static_cast<int>(i);
  }
  for (int k = 0; k < 3; ++k)
    if (xyz[k] < 0) r.fail(std::string("has no field ") + "xyz"[k]);
  if (width < 0 && declared < 0) r.fail("has neither WIDTH nor POINTS");
  if (width > kMaxCloudPoints || height > kMaxCloudPoints) check_count(r, std::max(width, height));
  const long long n = declared >= 0 ? declared : width * height;
  check_count(r, n);
  if (data == "binary_compressed") r.fail("has DATA binary_compressed, which is not read (save it as binary or ascii)");
  if (data != "ascii" && data != "binary") r.fail("has DATA '" + data + "' (ascii or binary)");
  const bool ascii = data == "ascii";
  std::vector<Eigen::Vector3d> points;
  points.reserve(std::min(n, kMaxReserve));
  std::vector<double> first(fields.size());
  for (long long p = 0; p < n; ++p) {
    for (std::size_t i = 0; i < fields.size(); ++i)
      for (int c = 0; c < fields[i].count; ++c) {
        const double v = ascii ? r.ascii() : r.binary(fields[i].type, false);
        if (c == 0) first[i] = v;
      }
    keep(points, Eigen::Vector3d(first[xyz[0]], first[xyz[1]], first[xyz[2]]));
  }
  return points;
}

}  // namespace

std::vector<Eigen::Vector3d> read_point_cloud(const std::string& path, const std::string& file,
                                              const std::string& field) {
  Reader r(path, file, field);
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".ply" && ext != ".pcd") r.fail("has an unknown extension (.ply or .pcd)");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec) || !r.in()) r.fail("does not exist or cannot be read");
  return ext == ".ply" ? read_ply(r) : read_pcd(r);
}

}  // namespace knotspan
