// SPDX-License-Identifier: GPL-3.0-or-later
#include "page_markers.h"

#include <array>

namespace powercrust::report::internal {
namespace {

struct KindStyle {
  Repair::Kind kind;
  const char* id;
  const char* label;
  const char* colour;
};

constexpr std::array<KindStyle, 5> kStyles{{
    {Repair::Kind::LabelSettled, "settled", "Labels settled (pole outvoted by its neighbours)", "#f77f00"},
    {Repair::Kind::TunnelFilled, "tunnel", "Tunnels filled (outer pole made inner)", "#00a651"},
    {Repair::Kind::BridgeCut, "bridge", "Bridges cut (inner pole made outer)", "#d4145a"},
    {Repair::Kind::ComponentRemoved, "component", "Components removed (their inner poles)", "#7b2cbf"},
    {Repair::Kind::VoidFilled, "void", "Voids filled (their outer poles)", "#0077b6"},
}};

}  // namespace

std::vector<MarkerLayer> repair_markers(const Result& result, std::size_t limit_per_kind) {
  std::vector<MarkerLayer> layers;
  for (const KindStyle& style : kStyles) {
    MarkerLayer layer{style.id, style.label, style.colour, 0, {}};
    for (const Repair& repair : result.repairs) {
      if (repair.kind != style.kind || repair.pole >= result.poles.size()) continue;
      if (layer.count++ >= limit_per_kind) continue;
      const Point& c = result.poles[repair.pole].center;
      layer.positions.insert(layer.positions.end(), {float(c.x()), float(c.y()), float(c.z())});
    }
    if (layer.count > 0) layers.push_back(std::move(layer));
  }
  return layers;
}

std::vector<MarkerLayer> handle_markers(const Result& result, std::size_t limit_per_kind) {
  std::vector<MarkerLayer> layers{
      {"kept-bridge", "Handles kept: the thinnest ball of each bridge", "#ff8c00", 0, {}},
      {"kept-tunnel", "Tunnels kept: the thinnest ball through each hole", "#00b4d8", 0, {}}};
  for (const HandleSite& site : result.handles) {
    MarkerLayer& layer = layers[site.kind == HandleSite::Kind::Bridge ? 0 : 1];
    if (layer.count++ >= limit_per_kind) continue;
    const Point& c = site.center;
    layer.positions.insert(layer.positions.end(), {float(c.x()), float(c.y()), float(c.z())});
  }
  std::vector<MarkerLayer> kept;
  for (MarkerLayer& layer : layers)
    if (layer.count > 0) kept.push_back(std::move(layer));
  return kept;
}

std::vector<float> boundary_segments(const mesh::PolyMesh& crust, std::size_t& edges) {
  std::vector<float> out;
  edges = 0;
  for (const auto e : crust.edges()) {
    if (crust.status(e).deleted() || !crust.is_boundary(e)) continue;
    ++edges;
    const auto h = crust.halfedge_handle(e, 0);
    for (const auto v : {crust.from_vertex_handle(h), crust.to_vertex_handle(h)}) {
      const auto& p = crust.point(v);
      out.insert(out.end(), {float(p[0]), float(p[1]), float(p[2])});
    }
  }
  return out;
}

}  // namespace powercrust::report::internal
