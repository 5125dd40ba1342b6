// SPDX-License-Identifier: GPL-3.0-or-later
#include "ply_reader.h"

#include <cmath>
#include <limits>
#include <vector>

#include "ply_header.h"
#include "ply_values.h"
#include "point_collector.h"
#include "read_error.h"

namespace powercrust::mesh::internal {
namespace {

// Which properties of the vertex element hold what: slot 0-2 x y z, 3-5
// nx ny nz (only if all three exist); -1 for properties read past.
struct VertexLayout {
  std::vector<int> slot;
  bool normals = false;
};

const PlyElement* find_element(const PlyHeader& h, const std::string& name, const std::string& path) {
  const PlyElement* found = nullptr;
  for (const PlyElement& e : h.elements) {
    if (e.name != name) continue;
    if (found) fail_at(path, e.line, "more than one '" + name + "' element");
    found = &e;
  }
  return found;
}

VertexLayout vertex_layout(const PlyElement& v, const std::string& path) {
  static const char* const kNames[6] = {"x", "y", "z", "nx", "ny", "nz"};
  int position[6];
  for (int k = 0; k < 6; ++k) {
    position[k] = v.find(kNames[k]);
    if (position[k] >= 0 && v.properties[position[k]].is_list) {
      fail_at(path, v.line, std::string("vertex property '") + kNames[k] + "' is a list");
    }
  }
  for (int k = 0; k < 3; ++k) {
    if (position[k] < 0) fail_at(path, v.line, std::string("vertex element has no '") + kNames[k] + "'");
  }
  VertexLayout layout;
  layout.normals = position[3] >= 0 && position[4] >= 0 && position[5] >= 0;
  layout.slot.assign(v.properties.size(), -1);
  for (int k = 0; k < (layout.normals ? 6 : 3); ++k) layout.slot[position[k]] = k;
  return layout;
}

// The range grid is read only when its shape is known and agrees.
bool use_grid(const PlyHeader& h, const PlyElement* grid, PointCloudData& out, const std::string& path) {
  if (!grid) return false;
  const long long cols = h.obj_info_integer("num_cols"), rows = h.obj_info_integer("num_rows");
  if (cols <= 0 || rows <= 0) return false;
  if (static_cast<unsigned long long>(cols) * static_cast<unsigned long long>(rows) != grid->count ||
      cols > std::numeric_limits<int>::max() || rows > std::numeric_limits<int>::max()) {
    fail_at(path, grid->line,
            "range_grid has " + std::to_string(grid->count) + " cells but obj_info says " +
                std::to_string(cols) + " x " + std::to_string(rows));
  }
  bool has_list = false;
  for (const PlyProperty& p : grid->properties) has_list = has_list || p.is_list;
  if (!has_list) fail_at(path, grid->line, "range_grid has no vertex index list");
  out.grid_width = static_cast<int>(cols);
  out.grid_height = static_cast<int>(rows);
  return true;
}

class PlyPointReader {
 public:
  PlyPointReader(PlyValueReader& values, const ReadOptions& options, PointCloudData& out)
      : values_(values), options_(options), out_(out) {}

  void vertices(const PlyElement& e, const VertexLayout& layout, bool keep_remap) {
    out_.points.reserve(e.count);  // safe: check_body_size bounded the count
    if (layout.normals) out_.normals.reserve(e.count);
    if (keep_remap) remap_.reserve(e.count);
    for (std::uint64_t i = 0; i < e.count; ++i) {
      values_.begin_record(e, i);
      double v[6] = {0, 0, 0, 0, 0, 0};
      for (std::size_t p = 0; p < e.properties.size(); ++p) {
        if (layout.slot[p] >= 0) v[layout.slot[p]] = values_.value(e.properties[p].type);
        else values_.skip(e.properties[p]);
      }
      values_.end_record();
      const Added added = add_point(out_, options_, v, layout.normals ? v + 3 : nullptr);
      if (added == Added::NonFinite) values_.fail_here("non-finite coordinate (NaN or infinity)");
      if (keep_remap) {
        remap_.push_back(added == Added::Yes ? static_cast<std::int32_t>(out_.points.size() - 1) : -1);
      }
    }
  }

  // Each cell's list holds the index of the vertex its pixel saw, or nothing.
  void grid(const PlyElement& e, std::uint64_t vertex_count) {
    out_.grid.reserve(e.count);
    for (std::uint64_t i = 0; i < e.count; ++i) {
      values_.begin_record(e, i);
      std::int32_t cell = -1;
      bool index_read = false;  // the first list is the index list
      for (const PlyProperty& p : e.properties) {
        if (!p.is_list || index_read) {
          values_.skip(p);
          continue;
        }
        index_read = true;
        const std::uint64_t n = values_.list_length(p.count_type);
        for (std::uint64_t k = 0; k < n; ++k) {
          const double index = values_.value(p.type);
          if (k == 0) cell = checked_index(index, vertex_count);
        }
      }
      values_.end_record();
      out_.grid.push_back(cell);
    }
  }

  void skip(const PlyElement& e) {
    if (e.properties.empty()) return;  // nothing stored, nothing to read
    for (std::uint64_t i = 0; i < e.count; ++i) {
      values_.begin_record(e, i);
      for (const PlyProperty& p : e.properties) values_.skip(p);
      values_.end_record();
    }
  }

  // Grid entries name file vertices; skipped vertices leave holes.
  void renumber_grid() {
    for (std::int32_t& cell : out_.grid) {
      if (cell >= 0) cell = remap_[static_cast<std::size_t>(cell)];
    }
  }

 private:
  std::int32_t checked_index(double index, std::uint64_t vertex_count) {
    if (!(index >= 0) || index != std::floor(index) || index >= static_cast<double>(vertex_count)) {
      values_.fail_here("range_grid index " + std::to_string(index) + " is not a vertex");
    }
    return static_cast<std::int32_t>(index);
  }

  PlyValueReader& values_;
  const ReadOptions& options_;
  PointCloudData& out_;
  std::vector<std::int32_t> remap_;
};

}  // namespace

PointCloudData read_ply(std::istream& in, std::uint64_t file_size, const std::string& path,
                        const ReadOptions& options) {
  const PlyHeader header = read_ply_header(in, path);
  const auto body_start = static_cast<std::uint64_t>(in.tellg());
  check_body_size(header, file_size > body_start ? file_size - body_start : 0, path);

  const PlyElement* vertex = find_element(header, "vertex", path);
  if (!vertex) fail(path, "no points (no vertex element)");
  if (vertex->count > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max())) {
    fail_at(path, vertex->line, "too many vertices");
  }
  const VertexLayout layout = vertex_layout(*vertex, path);

  PointCloudData out;
  const PlyElement* grid = find_element(header, "range_grid", path);
  const bool with_grid = use_grid(header, grid, out, path);

  const auto values = make_value_reader(in, header, path);
  PlyPointReader reader(*values, options, out);
  for (const PlyElement& e : header.elements) {
    if (&e == vertex) reader.vertices(e, layout, with_grid);
    else if (&e == grid && with_grid) reader.grid(e, vertex->count);
    else reader.skip(e);
  }
  values->finish();
  if (with_grid) reader.renumber_grid();
  return out;
}

}  // namespace powercrust::mesh::internal
