#pragma once
// The OpenMesh mesh types of the asset pipeline. OpenMesh stays inside tools/.
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

namespace fovea::assets {

// Double precision: cleaning and decimation compare areas and quadrics of
// scanned meshes whose coordinates span several orders of magnitude.
struct MeshTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::Normal);
};

using TriMesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;
// Only a vertex store while a file is read; faces are collected as raw polygons.
using PointStore = OpenMesh::PolyMesh_ArrayKernelT<MeshTraits>;

}  // namespace fovea::assets
