#include "motid/model/mesh.h"

#include <array>
#include <filesystem>
#include <map>
#include <system_error>
#include <utility>

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "motid/core/error.h"

namespace motid {

namespace {

// Appends the triangles of `node` and its descendants, with the accumulated node transform.
void CollectTriangles(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                      const Vector3& scale, TriangleMesh* out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
    const int first = static_cast<int>(out->vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      out->vertices.emplace_back(scale.x() * p.x, scale.y() * p.y, scale.z() * p.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines
      out->triangles.emplace_back(first + static_cast<int>(face.mIndices[0]),
                                  first + static_cast<int>(face.mIndices[1]),
                                  first + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    CollectTriangles(scene, *node.mChildren[c], transform, scale, out);
}

// Merges vertices at identical positions (files such as STL repeat them per face, with
// different normals) and drops triangles that collapse.
TriangleMesh Weld(const TriangleMesh& in) {
  TriangleMesh out;
  std::map<std::array<double, 3>, int> ids;
  std::vector<int> index(in.vertices.size());
  for (size_t i = 0; i < in.vertices.size(); ++i) {
    const Vector3& v = in.vertices[i];
    const auto [it, added] =
        ids.try_emplace({v.x(), v.y(), v.z()}, static_cast<int>(out.vertices.size()));
    if (added) out.vertices.push_back(v);
    index[i] = it->second;
  }
  for (const Eigen::Vector3i& t : in.triangles) {
    const Eigen::Vector3i w(index[t[0]], index[t[1]], index[t[2]]);
    if (w[0] != w[1] && w[1] != w[2] && w[2] != w[0]) out.triangles.push_back(w);
  }
  return out;
}

}  // namespace

TriangleMesh LoadMesh(const std::string& path, const Vector3& scale) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error("mesh file '" + path + "': not found");
  if (!scale.allFinite() || scale.prod() == 0.0)
    throw Error("mesh file '" + path + "': scale must be finite and non-zero");
  Assimp::Importer importer;
  // URDF meshes are used in the coordinates they are written in, whatever their declared up axis.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate);
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw Error("mesh file '" + path + "': " + importer.GetErrorString());
  TriangleMesh soup;
  CollectTriangles(*scene, *scene->mRootNode, aiMatrix4x4(), scale, &soup);
  TriangleMesh mesh = Weld(soup);
  if (mesh.triangles.empty()) throw Error("mesh file '" + path + "': no triangles");
  if (scale.prod() < 0.0) {
    for (Eigen::Vector3i& t : mesh.triangles) std::swap(t[1], t[2]);
  }
  return mesh;
}

}  // namespace motid
