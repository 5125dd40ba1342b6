// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The one parameter struct of the toolkit. The library, pcl::PowerCrust and
// both apps read these fields and nothing else; each field is documented here
// and only here. Names follow the paper (Amenta, Choi, Kolluri 2001, Fig. 17).
#include <cstdint>
#include <string>

namespace powercrust {

struct Options {
  // §3.2: the eight box corners added to the samples bound every Voronoi
  // cell. The box is this many times the samples' bounding box (the paper
  // uses 5). Must be > 1.
  double box_scale = 5.0;

  // §5.2 / §8: two polar balls "intersect deeply" when -cos(alpha) exceeds
  // this value, where alpha is the angle between the balls' tangent planes
  // at their intersection circle, i.e. when
  //   (r1^2 + r2^2 - d^2) / (2 r1 r2) > deep_intersection_cos.
  // The paper's default alpha = arccos(-0.4) gives 0.4. Range [0, 1).
  double deep_intersection_cos = 0.4;

  // Before the power diagram, a polar ball B is dropped (and its samples
  // handed over) when a larger kept ball A stands in for it: B lies inside
  // A grown by 0.2 r_B, and every sample on B's surface is within
  // pole_thinning times its nearest-neighbour spacing of A's surface (a
  // ball touching a box corner only goes for another such ball). This is
  // §7.3's redundancy test applied to all poles before labeling, largest
  // first; a ball so deep inside another would get its label anyway. It
  // keeps the power diagram near-linear on tubes, where thousands of nearly
  // equal balls along a core curve otherwise cut it into crossing thin
  // wedges, and the crust stays within that distance of every sample
  // (measured, 20k shapes: Hausdorff to the true surface unchanged; 0.5
  // doubles the error, 0.25 moves an offset sphere's vertices by 0.6%).
  // 0 = keep every pole (the paper's algorithm as written). Range [0, 1].
  double pole_thinning = 0.1;

  // §6.1 noise: the user's estimate lambda of r' (the sampling ratio). When
  // > 0, every sample's Voronoi cell gets the 'skinnyness' test: the lower
  // bound on LFS(s) from each Voronoi vertex x at angle beta > lambda to the
  // estimated normal, min_x d(s, x) sin(beta - lambda) / lambda; a pole
  // closer to s than that bound is discarded. 0 = off. Range [0, 1).
  double noise_lambda = 0.0;

  // Noise handling chosen from the data (not in the paper). When true, the
  // samples are measured before the Delaunay triangulation (Result::noise,
  // noise_estimate.cpp), on 4000 of them spread over the input order:
  // - the noise level: the median of the RMS residual of a degree-2 surface
  //   fitted to a sample and its 24 nearest, over its nearest-neighbour
  //   distance (curvature is fitted away, noise across the surface is not);
  // - the outlier fraction: those whose RMS distance to their 24 nearest
  //   exceeds kNoiseOutlierFactor times the average spacing.
  // Measured on 20k samples of eight shapes: clean (uniform or 10:1 in
  // density) below 0.01; Gaussian noise of 0.2% of the diagonal 0.39-0.49,
  // of 1% 0.97-1.06; 1% outliers in the box 0.18-0.5% outliers. Real scans:
  // the bunny's merged scans 0.17, the Happy Buddha's 0.42, the Berger et
  // al. scans 0.18-0.44 with 0-0.05% outliers. The choice adds to the
  // fields below what they leave at 0:
  // - level below 0.1 and no outlier: nothing, the output is the one of
  //   noise_auto false (clean data keeps the accuracy of its sharp edges);
  // - outliers: outlier_factor kNoiseOutlierFactor, or 2 above 0.1%;
  // - level 0.1 or more: the skinnyness test, noise_lambda 0.2;
  // - level 0.35 or more, or outliers above 0.1% on a noisy sample:
  //   smoothing with 48 x level neighbours (48 to 96), with sharp_corners
  //   as well (the smoothing keeps edges). At noise of 0.2% (levels
  //   0.39-0.50) it brings smooth 20k shapes from 0.7% of the diagonal to
  //   0.2%; on Berger daratech (0.44) the test alone left a crust rough
  //   enough that the handle removal cut the rings round its bolt holes
  //   into notches (genus 2);
  //   smoothed they stay holes (genus 8; README).
  // Result::options_used says what ran. false = the fields below as given.
  bool noise_auto = true;

  // Noisy scans, before the Delaunay triangulation (not in the paper). The
  // skinnyness test handles noise up to about the sample spacing; beyond it
  // (measured: 20k bumpy sphere and torus with Gaussian noise of 1% of the
  // diagonal, 1.6 spacings) the crust had genus 190-235 with or without the
  // test, and after the two steps below the right genus and Hausdorff
  // distance 0.9-1.1% of the diagonal.
  // outlier_factor > 0: a sample is dropped when the RMS distance to its 24
  // nearest samples exceeds outlier_factor times the samples' average
  // spacing (CGAL::remove_outliers, CGAL::compute_average_spacing). It finds
  // points far from every surface. Without smoothing and the skinnyness test
  // (clean samples: noise level below 0.1), samples that stand a spacing or
  // more off a cleanly sampled surface go too: no plane through them holds a
  // patch of their neighbours (outlier_removal.cpp), and when any went,
  // points are added on the sharp edges and corners of the samples left, as
  // the smoothing adds them (Statistics::edge_samples_added): 20k cubes and
  // cylinders on cubes with 1% outliers came 0.87-1.25% of the diagonal from
  // the true surface without, 0.51-0.82% with. On noisier samples those
  // near a surface are left to smoothing.
  double outlier_factor = 0.0;
  // smoothing_neighbors > 0: each sample is moved onto the degree-2 jet
  // surface fitted to it and those of its smoothing_neighbors - 1 nearest
  // samples that lie on its side of any sharp edge (as
  // CGAL::jet_smooth_point_set, but fitted to one face where normals
  // sharpened by bilateral filtering part by more than 30 degrees: a noisy
  // cube keeps its edges; noise_smoothing.cpp, edge_sides.cpp, on all
  // cores), smoothing_rounds times. The last round also adds a sample
  // every half spacing where the planes of two faces meet (three at a
  // corner), up to two spacings from a sample (edge_samples.cpp): random
  // samples leave strips along an edge where the crust cuts it off
  // (measured, 20k cube and cylinder on a cube under noise of 0.2% of the
  // diagonal, 3 draws: Hausdorff distance 0.88-1.22% of the diagonal
  // without, 0.69-1.03% with; the rest is at the corners). Where the
  // input's noise is about a spacing (level 0.7 or more, noise_estimate.h),
  // each round also moves the samples it left past an edge back onto it
  // (under noise of 1% of the diagonal: 2.4-3.04% -> 1.6-2.3%). Not for
  // clean data, where it only blurs. 0 = off; else 6 to 1000 and 1 to 20
  // rounds.
  unsigned smoothing_neighbors = 0;
  unsigned smoothing_rounds = 2;

  // §6.2 sharp corners: with noise_lambda > 0, a sample failing the test
  // loses both poles (not only the failing one), so that crust faces from
  // the well-sampled sides extend and meet at the sharp edge. After the
  // labeling, a sample whose two poles got the same label also loses its
  // second pole (a small ball in the edge that sticks out of both faces);
  // the power diagram of the remaining balls is recomputed, and its small
  // handles (handle_factor) are removed again.
  bool sharp_corners = false;

  // §7.1 intentional holes: when > 0, a crust face is omitted if its inner
  // and outer polar balls intersect deeply, -cos(alpha) > hole_intersection_cos,
  // and both radii exceed hole_factor times the local sample spacing. The
  // crust then has boundary where the data has big holes. On a well-sampled
  // surface inner and outer balls meet almost tangentially (Lemma 3:
  // -cos(alpha) near -1; measured: 99.9% of faces below -0.99 on a sphere),
  // across a hole at the angle the surface turns through over the opening:
  // -0.84 over a unit sphere's missing cap of radius 0.5, -0.53 at radius
  // 0.8. At -0.9 no face of the 8 clean 20k test shapes (smooth, uniform
  // and 10:1) is omitted, and both caps open along the rim in one loop; an
  // opening whose surface turns by less (cap radius 0.3: -0.95) cannot be
  // told from curvature by the angle and is closed. Sharp edges meet at
  // wide angles too: on a cube, --holes opens the edges (at -0.8 as well).
  double hole_factor = 0.0;
  double hole_intersection_cos = -0.9;

  // §7.2 offset surface: every inner polar ball grows by offset and every
  // outer one shrinks by it (negative = inward), balls with radius <= 0 are
  // dropped, and the power diagram is recomputed with the same labels.
  // Absolute length, in the units of the input.
  double offset = 0.0;

  // §7.3 medial axis simplification, when simplify_epsilon > 0: poles whose
  // polar ball touches samples that are all within simplify_epsilon of each
  // other are unstable and removed; then, largest balls first, a neighbour
  // of the same label contained in the ball grown by simplify_delta is
  // removed (recursively), and the power diagram of the remaining balls is
  // recomputed keeping their labels. Absolute lengths; delta usually < eps.
  double simplify_epsilon = 0.0;
  double simplify_delta = 0.0;

  // Label settling (not in the paper; false = the paper's labeling as
  // written). Fig. 8 labels a pole once, from the strongest belief it has
  // when it comes first in the queue, and labels poles with beliefs both
  // ways last; a pole with one weak vote can so be labeled before the
  // neighbours that would have outvoted it. After it, every pole weighs all
  // the evidence of §5.2 under the final labels (the deep-intersection
  // weights of its neighbours for their label, the opposite poles of its
  // samples for the other) and takes the label with the larger sum, until
  // no pole changes. Measured: two plates 0.04 thick and apart (200k
  // samples), joined at a corner by one ball labeled from a single 0.2
  // vote, come out as two pieces; the Happy Buddha's scans give genus 18
  // instead of 56, Berger dc 16 instead of 43.
  bool settle_labels = true;

  // Oriented normals as labeling evidence (not in the paper; only with
  // reconstruct's overload that takes normals, e.g. a scan's PLY normals or
  // pcl::PointNormal). A polar ball is empty, so the four samples on it are
  // those nearest its centre; seen from each, the ball is outer if it lies
  // on the side the sample's normal points to, else inner. In the settling
  // (settle_labels; none without it) each of the four votes for that side
  // with weight |cos| of the angle between its normal and the direction to
  // the centre: as much as one opposite pole's vote at most. Auto first
  // checks the normals against the labeling of Fig. 8 (each sample's two
  // poles): used when at least normal_agreement of them agree, used
  // flipped when at most 1 - normal_agreement do (oriented inward),
  // ignored otherwise (unoriented normals agree about half the time; so do
  // oriented ones where the labeling is mostly wrong: 0.55-0.8 on the thin
  // plates). Result::normals says which. Measured on the Berger scans with
  // their normals (agreement 0.97-0.99): genus dc 16 -> 7, daratech 6 ->
  // 2, anchor 4, gargoyle 2, lord_quas 0 unchanged; each of the 14 handle
  // sites dc keeps then has the normals around it on its side, where 7 of
  // its 32 had not. A ball resting 1.5 spacings above a box, noise 0.26
  // spacings: apart on 5 of 6 seeds, against 1 of 6 without the normals.
  enum class NormalUse : std::uint8_t { Off, Auto, On };
  NormalUse normal_use = NormalUse::Auto;
  double normal_agreement = 0.9;

  // Spurious handles (not in the paper; 0 = off, the paper as written).
  // After labeling, every handle of the solid whose thinnest cut is below
  // handle_factor times the local sample spacing (the largest
  // nearest-neighbour distance of the samples on a ball) is removed, by
  // relabeling the balls of that cut: a bridge (inner balls joining two
  // parts of the solid that also meet elsewhere) is cut, a tunnel (outer
  // balls through the solid) filled. Two passes: one ball at a time where
  // that removes exactly one handle; then, for handles of any length, the
  // inner and then the outer cells are grown largest ball first, and a cell
  // smaller than the limit that would close a loop is left out
  // (persistence of the union of balls filtered by size). Handles of the
  // shape, spanned by balls far larger than the spacing, stay: a torus
  // keeps its genus up to its tube's size (measured: 5.5 spacings at 4k
  // samples). Measured: the bunny scans had 8 one-ball handles; the Berger
  // scans daratech and dc went from genus 53 and 54 to 25 and 43.
  double handle_factor = 2.0;

  // Stray pieces (not in the paper), after labeling and small handles: a
  // connected piece of the solid (inner cells joined by power-diagram faces)
  // whose volume is below min_component_volume times the largest piece's
  // has its poles relabeled outer (floaters from outliers, bubbles of
  // noise); a void (outer cells the solid encloses, reaching neither the
  // box nor the hull) has its poles relabeled inner, unless keep_voids. The
  // result stays a power crust. 0 = keep every piece. Range [0, 1).
  double min_component_volume = 1e-3;
  bool keep_voids = false;

  // Locate the loops the labeled solid keeps (Result::handles): for each
  // handle and each tunnel, the ball where it is thinnest, from the
  // persistent homology of the inner and of the outer cells grown largest
  // ball first (GUDHI's persistent cohomology on the regular
  // triangulation). It reads the labels and changes nothing. Off by
  // default: measured on the Berger scans it adds 0.8-1.5 s to 9-11 s
  // (both cores) and 30% to the peak memory; scan2solid turns it on.
  bool locate_handles = false;

  // Crust vertices closer than this (relative to the samples' bounding-box
  // diagonal) along a crust edge become one vertex. Where many polar balls
  // meet near a sample, the power diagram has faces and edges far below any
  // scanner's precision; collapsing them removes slivers whose float
  // rounding makes faces cross. Measured on 20k-point spheres: crossing
  // triangle pairs 474 at 1e-7, 0 at 1e-5, 7 at 1e-4. Range [0, 1e-3].
  double weld_tolerance = 1e-5;

  // The crust as written out (float coordinates, each polygon fanned from
  // the corner whose fan has the best worst triangle) is checked for
  // triangles that cross, touch other than along shared edges and vertices,
  // or have no area: exact predicates, a grid broad phase (the same pairs
  // as CGAL Polygon Mesh Processing's self_intersections, about 3 times
  // faster). Where any do, CGAL's local repair (remove_self_intersections)
  // replaces the faces around them, first on the double coordinates, then
  // on the floats, each pass checked again against the rest and undone if
  // it did not help. It works on the polygons near the crossings; if pairs
  // are left, on the whole surface, with passes that may cut a handle
  // through a crossing (closed bubbles such a cut leaves, under 1% of the
  // faces of the smallest piece kept, are removed). The polygons it touched
  // become triangles. Triangles that share no corner and are not 2e-9 of
  // the diagonal apart along any axis of the separating axis test
  // (touching, to a tolerance; that gap is a lower bound of their distance)
  // are then pushed apart along their widest axis by that much, where that
  // makes no new contact. A crust with crossings on more than 1 polygon in
  // 50 is left as it is (and counted). Where float would crush the shape (a
  // float step above 1e-6 of the diagonal) the doubles are kept and checked.
  // false = the crust as extracted.
  bool repair_self_intersections = true;

  // Worker threads (oneTBB); 0 = all hardware threads. The noise handling
  // (CGAL's point-set processing), the per-cell and per-sample passes of
  // the poles step and the crust check's pair tests run in parallel; the
  // result is the same for any number. With two or more, the Delaunay
  // triangulation starts on a thread of its own during the noise estimate
  // (made again if the samples are then denoised), and the crust mesh's
  // vertex distances (powercrust::mesh) use as many. CGAL's Parallel_tag
  // triangulations were measured slower on 2 cores (1M ellipsoid Delaunay
  // 3.9-7 s sequential, 5.6-31 s with 2 threads), so both stay sequential.
  unsigned threads = 0;
};

// outlier_factor of the noise handling, and the limit of the outlier
// fraction that noise_auto measures.
constexpr double kNoiseOutlierFactor = 4.0;

// Noise handling for noisy scans, as measured (see outlier_factor): the
// skinnyness test with lambda, outlier_factor 4, smoothing_neighbors 48;
// noise_auto off (the caller knows the data is noisy).
// The apps' --noise and pcl::PowerCrust::setNoiseHandling set this.
void enable_noise_handling(Options& options, double lambda = 0.2);

// Throws powercrust::Error naming the first field out of its range.
void validate(const Options& options);

// The oneTBB workers that Options::threads = `threads` runs on: at most the
// hardware's threads, above which oneTBB runs no more anyway and warns on
// stderr when asked to; 0 (all of them) stays 0.
unsigned worker_threads(unsigned threads);

// Options::NormalUse by name, as the apps and Python spell it: "auto", "on",
// "off". normal_use_from_name throws powercrust::Error on any other name.
const char* normal_use_name(Options::NormalUse use);
Options::NormalUse normal_use_from_name(const std::string& name);

}  // namespace powercrust
