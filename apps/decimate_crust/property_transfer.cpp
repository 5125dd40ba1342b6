// SPDX-License-Identifier: GPL-3.0-or-later
#include "property_transfer.h"

#include <string>

namespace powercrust::decimate::internal {
namespace {

struct VertexKind {
  template <class T>
  using Handle = OpenMesh::VPropHandleT<T>;
  template <class Mesh>
  static auto properties(const Mesh& m) {
    return std::make_pair(m.vprops_begin(), m.vprops_end());
  }
};

struct FaceKind {
  template <class T>
  using Handle = OpenMesh::FPropHandleT<T>;
  template <class Mesh>
  static auto properties(const Mesh& m) {
    return std::make_pair(m.fprops_begin(), m.fprops_end());
  }
};

// Copies `property` if its values are T; false if they are not.
template <class T, class Kind, class To>
bool transfer_as(const OpenMesh::BaseProperty& property, To& to, const std::vector<int>& source) {
  const auto* typed = dynamic_cast<const OpenMesh::PropertyT<T>*>(&property);
  if (!typed) return false;
  typename Kind::template Handle<T> handle;
  if (!to.get_property_handle(handle, property.name())) to.add_property(handle, property.name());
  OpenMesh::PropertyT<T>& target = to.property(handle);
  target.set_persistent(true);  // so that write_mesh stores it
  for (std::size_t i = 0; i < source.size(); ++i) target[int(i)] = (*typed)[source[i]];
  return true;
}

// Only persistent properties: the others are OpenMesh's own (status,
// normals) or scratch data, which the target mesh has or computes itself.
template <class Kind, class From, class To>
void transfer(const From& from, To& to, const std::vector<int>& source) {
  const auto [first, last] = Kind::properties(from);
  for (auto it = first; it != last; ++it) {
    if (!*it || !(*it)->persistent()) continue;
    const OpenMesh::BaseProperty& p = **it;
    transfer_as<int, Kind>(p, to, source) || transfer_as<unsigned, Kind>(p, to, source) ||
        transfer_as<float, Kind>(p, to, source) || transfer_as<double, Kind>(p, to, source) ||
        transfer_as<OpenMesh::Vec3d, Kind>(p, to, source);
  }
}

}  // namespace

template <class From, class To>
void transfer_vertex_properties(const From& from, To& to, const std::vector<int>& source) {
  transfer<VertexKind>(from, to, source);
}

template <class From, class To>
void transfer_face_properties(const From& from, To& to, const std::vector<int>& source) {
  transfer<FaceKind>(from, to, source);
}

template void transfer_vertex_properties(const mesh::PolyMesh&, mesh::TriMesh&, const std::vector<int>&);
template void transfer_vertex_properties(const mesh::TriMesh&, mesh::PolyMesh&, const std::vector<int>&);
template void transfer_face_properties(const mesh::PolyMesh&, mesh::TriMesh&, const std::vector<int>&);
template void transfer_face_properties(const mesh::TriMesh&, mesh::PolyMesh&, const std::vector<int>&);

}  // namespace powercrust::decimate::internal
