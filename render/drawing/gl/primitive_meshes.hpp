// Meshes of simple solids, centred on their mesh frame's origin as URDF's
// <box>, <cylinder> and <sphere> are, and vertex normals for triangle soups.
// All wind counter-clockwise seen from outside.
#pragma once

#include <Eigen/Core>

#include "render/drawing/gl/mesh_data.hpp"

namespace rowsim::render {

// A box with edges along the mesh axes; size_m = full edge lengths x, y, z
// [m], each > 0. Flat-shaded: 4 vertices and 2 triangles a face.
MeshData boxMesh(const Eigen::Vector3f& size_m);

// A closed cylinder, axis along mesh z, from z = -length_m/2 to +length_m/2;
// radius_m, length_m [m] > 0; segments >= 3 around the axis. Smooth sides,
// flat caps.
MeshData cylinderMesh(float radius_m, float length_m, int segments = 24);

// A UV sphere; radius_m [m] > 0, segments >= 3 around mesh z, rings >= 2
// from pole to pole.
MeshData sphereMesh(float radius_m, int segments = 24, int rings = 12);

// Sets every vertex normal to the area-weighted mean of the normals of the
// triangles that use it (a mesh without shared vertices, like an STL soup,
// comes out flat-shaded). Normals are resized to match the positions; a
// vertex in no triangle of non-zero area gets +z. Throws
// std::invalid_argument if the indices are no triangle list into positions_m.
void computeVertexNormals(MeshData& mesh);

}  // namespace rowsim::render
