#include "tools/assets/decimation.hpp"

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalDeviationT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

namespace fovea::assets {

DecimationResult decimateToTriangles(TriMesh& mesh, std::size_t targetTriangles,
                                     double maxNormalDeviationDeg) {
  DecimationResult result;
  result.trianglesBefore = mesh.n_faces();
  result.trianglesAfter = mesh.n_faces();
  if (targetTriangles >= mesh.n_faces()) return result;

  mesh.update_face_normals();  // the normal-deviation module starts from them
  OpenMesh::Decimater::DecimaterT<TriMesh> decimater(mesh);
  OpenMesh::Decimater::ModQuadricT<TriMesh>::Handle quadric;
  OpenMesh::Decimater::ModNormalDeviationT<TriMesh>::Handle deviation;
  decimater.add(quadric);
  decimater.add(deviation);
  // The quadric orders the collapses and has no error limit: only the target
  // count, and the deviation guard, stop decimation.
  decimater.module(quadric).unset_max_err();
  decimater.module(deviation).set_normal_deviation(maxNormalDeviationDeg);
  decimater.initialize();
  decimater.decimate_to_faces(0, targetTriangles);
  mesh.garbage_collection();
  result.trianglesAfter = mesh.n_faces();
  return result;
}

}  // namespace fovea::assets
