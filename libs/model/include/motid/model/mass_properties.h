// Mass properties of a homogeneous solid bounded by a closed triangle mesh.
#pragma once

#include "motid/model/mesh.h"
#include "motid/spatial/inertia.h"
#include "motid/spatial/types.h"

namespace motid {

/// Volume, mass, centre of mass and inertia of a homogeneous solid, in the mesh frame.
struct MassProperties {
  double volume = 0.0;                    ///< [m^3]
  double mass = 0.0;                      ///< [kg]
  Vector3 com = Vector3::Zero();          ///< centre of mass [m]
  Matrix3 inertia_com = Matrix3::Zero();  ///< inertia about the centre of mass, mesh axes [kg m^2]

  /// The same body as a SpatialInertia in the mesh frame.
  SpatialInertia ToSpatialInertia() const { return SpatialInertia(mass, com, inertia_com); }
};

/// True if the mesh is a closed, consistently oriented surface: every edge is traversed as often in
/// one direction as in the other by the triangles that use it (for a manifold mesh: exactly two
/// triangles, in opposite directions). Vertices at identical positions count as one, so unwelded
/// triangle soups (e.g. STL) are judged by their geometry; triangles with two coincident corners
/// are ignored.
bool IsClosedMesh(const TriangleMesh& mesh);

/// Mass properties of the solid enclosed by a closed, consistently oriented triangle mesh of
/// uniform density, by the divergence theorem: each triangle spans a signed tetrahedron with a
/// reference point, and the tetrahedra's volume, first and second moments are summed exactly.
/// The result does not depend on whether the triangles face outward or inward.
/// @param mesh     vertices [m] in the mesh frame.
/// @param density  [kg/m^3], > 0.
/// Throws motid::Error if the density is not positive, the mesh is not closed, or it encloses no
/// volume.
MassProperties ComputeMassProperties(const TriangleMesh& mesh, double density);

}  // namespace motid
