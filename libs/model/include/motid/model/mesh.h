// Triangle meshes for link geometry, read with assimp.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "motid/spatial/types.h"

namespace motid {

/// An indexed triangle mesh. Vertices are positions in the mesh frame [m]; each triangle holds
/// three indices into `vertices`, counter-clockwise seen from outside (outward normal by the
/// right-hand rule) for a closed mesh.
struct TriangleMesh {
  std::vector<Vector3> vertices;
  std::vector<Eigen::Vector3i> triangles;
};

/// Reads every triangle of a mesh file (STL, COLLADA .dae, Wavefront OBJ and the other formats
/// assimp imports) into one mesh. Node transforms of the file's scene graph and the unit of a
/// COLLADA file are applied; the COLLADA up axis is ignored, so coordinates are taken as they are
/// written (the URDF convention). Polygons are triangulated, vertices at identical positions
/// merged, and points, lines and triangles that collapse to a line dropped.
/// @param path   the mesh file.
/// @param scale  per-axis scale applied to the vertices, as in URDF `<mesh scale="...">`; a
///               mirroring scale (negative product) reverses the triangles so normals stay
///               outward.
/// Throws motid::Error naming the file if it cannot be read or holds no triangle.
TriangleMesh LoadMesh(const std::string& path, const Vector3& scale = Vector3::Ones());

}  // namespace motid
