// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstddef>

#include "powercrust/polygons.h"

namespace powercrust {

// What a polygon surface is, combinatorially. The power crust must always
// come out closed, manifold and consistently oriented (a solid's boundary).
struct SurfaceTopology {
  std::size_t vertices = 0;  // vertices used by at least one face
  std::size_t edges = 0;
  std::size_t faces = 0;
  std::size_t boundary_edges = 0;       // edges with one face
  std::size_t non_manifold_edges = 0;   // edges with more than two faces
  std::size_t misoriented_edges = 0;    // two faces traverse it the same way
  std::size_t non_manifold_vertices = 0;  // faces around it form >1 fan
  std::size_t degenerate_faces = 0;     // fewer than 3 distinct corners
  std::size_t components = 0;
  long euler_characteristic = 0;        // V - E + F

  bool closed() const { return boundary_edges == 0; }
  bool manifold() const { return non_manifold_edges == 0 && non_manifold_vertices == 0; }
  bool oriented() const { return misoriented_edges == 0; }
  bool closed_oriented_manifold() const {
    return faces > 0 && closed() && manifold() && oriented() && degenerate_faces == 0;
  }
  // Genus of a closed orientable surface: sum over components of
  // 1 - chi_i / 2, which equals components - chi / 2. Meaningful only when
  // closed_oriented_manifold().
  long genus() const { return static_cast<long>(components) - euler_characteristic / 2; }
};

SurfaceTopology check_surface(const Polygons& faces, std::size_t vertex_count);

}  // namespace powercrust
