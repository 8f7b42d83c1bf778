#pragma once
// The files a model was read from, by content, so that a pickled Robot or Scene is the same model on another
// machine: each file relative to the folder all of them share (so a scene's "../models/ur5e.urdf" still
// resolves), written back into a private folder of this process when unpickled.
#include <string>
#include <vector>

namespace knotspan::python {

/// Files above this size are refused when pickling: a pickle travels through memory and the network (the
/// largest shipped scene file, the tabletop point cloud, is under 1 MB).
inline constexpr std::size_t kMaxBundledFileBytes = 256u << 20;

struct BundledFile {
  std::string relative;  // below the bundle's root: no "..", not absolute
  std::string bytes;
  std::string source;    // the path it was read from (not pickled)
};

struct FileBundle {
  std::vector<BundledFile> files;
  /// Where `path` (one of those given to bundle_files) sits in the bundle; "" for an empty path.
  std::string relative_of(const std::string& path) const;
};

/// The files (absolute or relative to the working directory; empty entries skipped, repeats once) relative to
/// their deepest common folder. Throws InputError naming a file that cannot be read or is too large (`what`
/// says whose it is, e.g. "Robot").
FileBundle bundle_files(const std::vector<std::string>& paths, const std::string& what);

/// Writes the bundle below this process's private temporary folder (removed when the process exits), in a
/// sub-folder named by the bundle's content hash so unpickling the same model again writes nothing, and returns
/// that sub-folder. Throws InputError for an entry that is absolute or climbs out with "..".
std::string materialize(const FileBundle& bundle);

}  // namespace knotspan::python
