// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Names of the OpenMesh properties that crust_mesh() and medial_axis_mesh()
// attach. Every one is persistent, so .om files keep them all and .ply files
// keep the scalar ones (see mesh_io.h). Kept free of OpenMesh so that code
// which only needs the names does not pull it in.

namespace powercrust::mesh::property {

// Crust mesh (crust_mesh), per face: the two power-diagram cells the face
// separates (§3.3).
inline constexpr const char* inner_pole = "inner_pole";      // int, index into Result::poles
inline constexpr const char* outer_pole = "outer_pole";      // int, index into Result::poles
inline constexpr const char* inner_radius = "inner_radius";  // double, radius of inner_pole's ball
inline constexpr const char* outer_radius = "outer_radius";  // double, radius of outer_pole's ball
inline constexpr const char* inner_center = "inner_center";  // OpenMesh::Vec3d, centre of inner_pole
inline constexpr const char* outer_center = "outer_center";  // OpenMesh::Vec3d, centre of outer_pole

// Crust mesh, per vertex.
// double: distance to the nearest inner pole centre, a thickness estimate
// (the inner poles approximate the medial axis).
inline constexpr const char* thickness = "thickness";
// double: distance to the nearest pole of either label (inner or outer), an
// estimate of the local feature size (§2).
inline constexpr const char* lfs = "lfs";

// Medial axis mesh (medial_axis_mesh), per vertex.
inline constexpr const char* radius = "radius";  // double, polar ball radius
inline constexpr const char* pole = "pole";      // int, index into Result::poles

// Medial axis mesh, mesh-level std::vector<int>: the power-shape edges in no
// triangle, as flattened vertex-index pairs (a0 b0 a1 b1 ...). Kept by .om
// only: PLY, OFF, OBJ and STL have no place for it.
inline constexpr const char* lone_edges = "lone_edges";

}  // namespace powercrust::mesh::property
