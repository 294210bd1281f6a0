#include "ui/scene/visual_mesh.h"

#include <map>
#include <mutex>
#include <utility>

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <assimp/Importer.hpp>

#include "core/base/error.h"

namespace railflex::scene {

namespace {

void appendNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, vtkPoints* points,
                vtkCellArray* triangles) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const vtkIdType first = points->GetNumberOfPoints();
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      points->InsertNextPoint(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
      const vtkIdType ids[3] = {first + face.mIndices[0], first + face.mIndices[1], first + face.mIndices[2]};
      triangles->InsertNextCell(3, ids);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) appendNode(scene, *node.mChildren[c], transform, points, triangles);
}

vtkSmartPointer<vtkPolyData> read(const std::filesystem::path& file) {
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    throw InputError(file.string(), "", std::string("a mesh file assimp can read: ") + importer.GetErrorString());
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> triangles;
  appendNode(*scene, *scene->mRootNode, aiMatrix4x4(), points, triangles);
  if (triangles->GetNumberOfCells() == 0) throw InputError(file.string(), "", "a mesh with at least one triangle");
  vtkNew<vtkPolyData> raw;
  raw->SetPoints(points);
  raw->SetPolys(triangles);
  // Smooth shading where faces meet at less than 30 degrees, sharp edges kept.
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(raw);
  normals->SetFeatureAngle(30.0);
  normals->Update();
  return normals->GetOutput();
}

}  // namespace

vtkSmartPointer<vtkPolyData> readVisualMesh(const std::filesystem::path& file) {
  std::error_code ec;
  const auto time = std::filesystem::last_write_time(file, ec);
  if (ec) throw InputError(file.string(), "", "an existing, readable mesh file");
  static std::mutex mutex;
  static std::map<std::pair<std::string, std::filesystem::file_time_type>, vtkSmartPointer<vtkPolyData>> cache;
  const auto key = std::make_pair(std::filesystem::absolute(file).lexically_normal().string(), time);
  {
    const std::lock_guard lock(mutex);
    if (const auto it = cache.find(key); it != cache.end()) return it->second;
  }
  auto mesh = read(file);
  const std::lock_guard lock(mutex);
  cache[key] = mesh;
  return mesh;
}

}  // namespace railflex::scene
