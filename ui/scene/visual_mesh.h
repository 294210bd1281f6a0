#pragma once
// Visual meshes of bodies, read with assimp (STL, OBJ, glTF/GLB, PLY, 3DS, COLLADA, ... whatever assimp
// reads). All meshes of the file become one triangle poly data with the file's node transforms applied;
// coordinates are taken as metres in the body frame (scenario.md). A file is read once and cached by its
// path and modification time, since the scene is rebuilt on every edit.
#include <filesystem>

#include <vtkSmartPointer.h>

class vtkPolyData;

namespace railflex::scene {

// Throws InputError naming the file and what assimp reported when it cannot be read or holds no
// triangles.
vtkSmartPointer<vtkPolyData> readVisualMesh(const std::filesystem::path& file);

}  // namespace railflex::scene
