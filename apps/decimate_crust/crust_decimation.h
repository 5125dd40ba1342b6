// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Decimating a power crust: its convex polygons fanned into triangles (each
// triangle keeping its polygon's face properties), OpenMesh's quadric
// decimater with normal-flip checks down to a fraction of the triangles,
// and the result back as a PolyMesh that write_mesh can write.
#include <cstddef>

#include "powercrust/mesh/poly_mesh.h"

namespace powercrust::decimate {

// Fan triangulation of every face (right for the crust: its faces are
// convex). Vertex i stays vertex i; every persistent vertex property and
// every persistent face property of a supported type (int, unsigned, float,
// double, Vec3d) is copied, a face's values going to each of its triangles.
mesh::TriMesh triangulate(const mesh::PolyMesh& polygons);

// The triangle mesh as a PolyMesh (garbage-collected first if needed), with
// the same persistent vertex and face properties.
mesh::PolyMesh to_poly_mesh(const mesh::TriMesh& triangles);

struct DecimationReport {
  std::size_t polygons = 0;          // faces of the input PolyMesh
  std::size_t triangles = 0;         // after the fan triangulation
  std::size_t target_triangles = 0;  // ratio * triangles, rounded, at least 4
  std::size_t faces = 0;             // after decimation
  std::size_t vertices_before = 0, vertices = 0;
};

// Collapses edges by least quadric error (ModQuadricT), refusing collapses
// that turn a face normal by more than max_normal_turn_degrees
// (ModNormalFlippingT), until at most ratio * (the triangle count) faces
// are left or no legal collapse remains; then garbage-collects. OpenMesh
// only makes collapses that keep the surface manifold, so a closed crust
// stays closed. Throws powercrust::Error for ratio outside (0, 1] or a mesh
// without faces.
DecimationReport decimate(mesh::TriMesh& triangles, double ratio,
                          double max_normal_turn_degrees = 60.0);

// Throws powercrust::Error unless 0 < ratio <= 1: for checking arguments
// before any work is done.
void check_ratio(double ratio);

// The three steps: triangulate, decimate to ratio of the triangles, back to
// a PolyMesh (of triangles).
mesh::PolyMesh decimate_crust(const mesh::PolyMesh& crust, double ratio,
                              DecimationReport* report = nullptr);

}  // namespace powercrust::decimate
