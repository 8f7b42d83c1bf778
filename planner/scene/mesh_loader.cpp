// Mesh files through assimp. Triangulate turns polygons into triangles; PreTransformVertices bakes the node
// hierarchy (Collada files place their geometry with node transforms) into the vertices. Vertices are then
// welded by exact position ourselves, because assimp's JoinIdenticalVertices also compares normals, and STL
// stores one normal per face, so without the weld no edge of an STL file would be shared and no STL closed.
#include "planner/scene/mesh_loader.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <filesystem>
#include <map>
#include <tuple>

#include "planner/scene/scene_bounds.hpp"
#include "planner/util/errors.hpp"

namespace knotspan {

Mesh load_mesh(const std::string& path, const Eigen::Vector3d& scale, const Eigen::Matrix3d& rotation,
               const Eigen::Vector3d& center, const std::string& file, const std::string& field) {
  auto fail = [&](const std::string& what) { throw_input_error(file, field, "mesh '" + path + "' " + what); };
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".stl" && ext != ".obj" && ext != ".dae") fail("has an unknown extension (.stl, .obj or .dae)");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) fail("does not exist or is not a file");
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > kMaxMeshFileBytes)
    fail("is " + std::to_string(bytes) + " bytes, above the largest supported " +
         std::to_string(kMaxMeshFileBytes) + " (kMaxMeshFileBytes; assimp reads it whole)");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                     aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (!scene) fail(std::string("cannot be read: ") + importer.GetErrorString());
  std::size_t faces = 0;  // counted before any is kept
  for (unsigned k = 0; k < scene->mNumMeshes; ++k) faces += scene->mMeshes[k]->mNumFaces;
  if (faces > kMaxMeshTriangles)
    fail("has " + std::to_string(faces) + " faces, above the largest supported " +
         std::to_string(kMaxMeshTriangles) +
         " triangles (kMaxMeshTriangles; every sample near a mesh scans them all)");
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  std::map<std::tuple<double, double, double>, int> index;
  for (unsigned k = 0; k < scene->mNumMeshes; ++k) {
    const aiMesh* mesh = scene->mMeshes[k];
    std::vector<int> welded(mesh->mNumVertices);
    for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
      const aiVector3D& v = mesh->mVertices[i];
      const auto [it, fresh] = index.try_emplace({v.x, v.y, v.z}, static_cast<int>(vertices.size()));
      if (fresh) vertices.emplace_back(v.x, v.y, v.z);
      welded[i] = it->second;
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      triangles.push_back({welded[face.mIndices[0]], welded[face.mIndices[1]], welded[face.mIndices[2]]});
    }
  }
  Mesh m;
  const std::string problem = make_mesh(vertices, triangles, scale, rotation, center, m);
  if (!problem.empty()) fail(problem);
  return m;
}

}  // namespace knotspan
