// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>  // Point::cross, used by every client

#include "powercrust/options.h"
#include "powercrust/polygons.h"

namespace powercrust {

using Point = Eigen::Vector3d;
using Index = std::uint32_t;
// In Result::input_to_sample: an input point removed as an outlier.
constexpr Index kNoSample = 0xffffffffu;

enum class PoleLabel : std::uint8_t { Unlabeled = 0, Inner = 1, Outer = 2 };

// A pole: the centre of a polar ball (§3.2) with the ball's radius.
struct Pole {
  Point center;
  double radius = 0;
  PoleLabel label = PoleLabel::Unlabeled;
  // The weighting hid this ball: it has no cell in the power diagram. It is
  // still labeled (through its samples) but bounds no crust face.
  bool hidden = false;
  // Not in the final power diagram: dropped by the offset (radius <= 0) or
  // by medial axis simplification (§7.3). radius is then the last used.
  bool removed = false;
};

// The power crust (§3.3): the power-diagram faces between inner and outer
// cells. Every vertex is a power-diagram vertex; faces are convex polygons
// oriented counter-clockwise seen from outside (normals point outward).
struct Crust {
  std::vector<Point> vertices;
  Polygons faces;
  std::vector<Index> inner_pole;  // per face: the pole of the inner cell
  std::vector<Index> outer_pole;  // per face: the pole of the outer cell
};

// The power shape (§3.4): the approximate interior medial axis. Vertex i is
// the centre of pole vertex_pole[i], with that pole's radius.
struct PowerShape {
  std::vector<Index> vertex_pole;
  std::vector<std::array<Index, 3>> triangles;
  // Regular-triangulation edges between inner poles in no triangle above.
  std::vector<std::array<Index, 2>> edges;
};

// A pole whose label a practical step changed after the labeling of Fig. 8,
// so that front ends can show where the solid was repaired.
struct Repair {
  enum class Kind : std::uint8_t {
    TunnelFilled,      // outer pole made inner (Options::handle_factor)
    BridgeCut,         // inner pole made outer (Options::handle_factor)
    ComponentRemoved,  // inner pole of a piece below Options::min_component_volume
    VoidFilled,        // outer pole of an enclosed void (Options::keep_voids)
    LabelSettled,      // pole outvoted by its neighbours (Options::settle_labels)
  };
  Kind kind;
  Index pole;
};

// Where a loop of the solid is thinnest, for every loop the solid keeps
// (Result::handles): a persistent class of the union of same-label cells
// grown largest ball first, born at this ball. A bridge is a loop through
// the solid (a handle: its thinnest cut is about this ball's diameter); a
// tunnel is a loop of the outside through a hole of the solid (the hole is
// about this ball's diameter across). A closed surface of genus g bounding
// one piece without voids has g loops of each kind.
struct HandleSite {
  enum class Kind : std::uint8_t { Bridge, Tunnel };
  Kind kind = Kind::Bridge;
  Index pole = 0;  // the ball where the loop closes (an index into Result::poles)
  Point center = Point::Zero();
  double radius = 0;
  double size = 0;  // radius / the local sample spacing
  unsigned loops = 1;  // independent loops closed at this ball (usually 1)
};

struct Statistics {
  std::size_t input_points = 0;
  std::size_t samples = 0;             // after merging duplicates
  std::size_t duplicates_merged = 0;
  std::size_t outliers_removed = 0;     // Options::outlier_factor
  std::size_t samples_smoothed = 0;    // Options::smoothing_neighbors
  double mean_smoothing_shift = 0;     // mean distance a sample moved
  std::size_t edge_samples_added = 0;  // on sharp edges and corners (smoothing, or clean outlier removal)
  double noise_estimate_seconds = 0;   // Options::noise_auto, within Phase::Preparing
  std::size_t delaunay_cells = 0;
  std::size_t poles = 0;
  std::size_t hidden_poles = 0;
  std::size_t inner_poles = 0;
  std::size_t outer_poles = 0;
  std::size_t power_cells = 0;         // finite regular-triangulation cells
  std::size_t poles_discarded_noise = 0;   // §6.1 skinnyness test
  std::size_t samples_without_poles = 0;   // §6.2 both poles discarded
  std::size_t poles_same_side = 0;         // §6.2 second pole labeled as the first
  std::size_t poles_thinned = 0;           // inside a larger pole (Options::pole_thinning)
  std::size_t labels_settled = 0;          // poles relabeled (Options::settle_labels)
  std::size_t tunnels_filled = 0;          // outer poles relabeled (Options::handle_factor)
  std::size_t bridges_cut = 0;             // inner poles relabeled (Options::handle_factor)
  std::size_t components_removed = 0;      // pieces below Options::min_component_volume
  std::size_t voids_filled = 0;            // enclosed outer pieces (Options::keep_voids)
  std::size_t faces_omitted_holes = 0;     // §7.1
  std::size_t balls_dropped_offset = 0;    // §7.2 radius <= 0
  std::size_t poles_unstable = 0;          // §7.3 epsilon
  std::size_t poles_redundant = 0;         // §7.3 delta
  std::size_t crust_vertices = 0;
  std::size_t crust_faces = 0;
  // Power-diagram faces dropped: unbounded (never, with consistent labels),
  // or left with fewer than three corners by welding.
  std::size_t degenerate_faces_dropped = 0;
  // Power vertices merged with a neighbour less than weld_tolerance away:
  // where five or more polar balls meet in one point (every sample is one).
  std::size_t crust_vertices_welded = 0;
  // Vertices duplicated because the faces around them formed several fans
  // (inner cells touching only at a vertex): each copy is a separate vertex.
  std::size_t non_manifold_vertices_split = 0;
  // Vertices moved apart (by 1e-2 of the weld tolerance) because another
  // sheet of the crust had a vertex at the same point.
  std::size_t crust_vertices_separated = 0;
  // Triangle pairs of the crust as written (float coordinates, each polygon
  // fanned) that crossed, touched, had no area or, sharing no corner, were
  // not 2e-9 of the diagonal apart along any separating axis, before the repair, and after it (0
  // unless it failed); the polygons it replaced by triangles.
  std::size_t crust_self_intersections_found = 0;
  std::size_t crust_self_intersections_left = 0;
  std::size_t crust_faces_retriangulated = 0;
  std::size_t power_shape_vertices = 0;
  std::size_t power_shape_triangles = 0;
  std::size_t power_shape_edges = 0;
  std::array<double, 9> phase_seconds{};  // indexed by Phase
};

// Options::noise_auto: the samples' noise as measured before the Delaunay
// triangulation (the definitions are at Options::noise_auto).
struct NoiseEstimate {
  bool measured = false;        // false: noise_auto off, or too few samples
  std::size_t probes = 0;       // samples measured
  double level = 0;             // residual over nearest-neighbour distance
  double outlier_fraction = 0;  // of the probes
};

// Options::normal_use: the normals given to reconstruct, checked against the
// labeling of Fig. 8 and used (or not) in the settling.
struct NormalCheck {
  std::size_t samples = 0;  // samples with a usable normal
  std::size_t pairs = 0;    // their (sample, labeled pole) pairs compared
  double agreement = 0;     // fraction of the pairs whose pole is on the normal's side
  bool used = false;
  bool flipped = false;     // used, pointing inward
};

struct Result {
  // The samples used: the input without exact duplicates (and without
  // outliers, smoothed, when asked), in input order of first appearance;
  // input_to_sample maps every input point to one of them, or to kNoSample.
  std::vector<Point> samples;
  std::vector<Index> input_to_sample;
  // Per sample, the unit normal the input gave it (its first input point's;
  // zero where none was given), as the labeling read it; empty when the
  // input had no normals (reconstruct_with_normals).
  std::vector<Point> sample_normals;

  std::vector<Pole> poles;
  // The samples of pole p (those whose Voronoi cell has p as a pole) are
  // pole_samples[pole_sample_offsets[p] .. pole_sample_offsets[p + 1]).
  std::vector<Index> pole_sample_offsets;
  std::vector<Index> pole_samples;

  // Every pole relabeled after the labeling, in the order it happened.
  std::vector<Repair> repairs;
  // The loops of the labeled solid, thinnest first (HandleSite::size;
  // Options::locate_handles; empty otherwise).
  std::vector<HandleSite> handles;

  Crust crust;
  PowerShape power_shape;
  Statistics stats;
  NoiseEstimate noise;
  NormalCheck normals;
  // The options the reconstruction ran with: those given, with the noise
  // handling that Options::noise_auto chose.
  Options options_used;
};

}  // namespace powercrust
