#include "ui/scene/route_map.h"

#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

namespace railflex::scene {

RouteMap::RouteMap(const track::Route& route) {
  if (route.geometry) route_ = route;
}

Eigen::Matrix4d RouteMap::frame(double s) const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  if (!route_) {
    m(0, 3) = s;
    return m;
  }
  const track::TrackFrame f = route_->frameAt(s);
  m.topLeftCorner<3, 3>() = f.A_inertial_local;
  m.topRightCorner<3, 1>() = f.origin;
  return m;
}

Eigen::Vector3d RouteMap::toWorld(const Eigen::Vector3d& developed) const {
  if (!route_) return developed;
  const Eigen::Vector4d local(0.0, developed.y(), developed.z(), 1.0);
  return (frame(developed.x()) * local).head<3>();
}

Eigen::Matrix4d RouteMap::poseToWorld(const Eigen::Matrix4d& developed_pose) const {
  if (!route_) return developed_pose;
  Eigen::Matrix4d local = developed_pose;
  const double s = local(0, 3);
  local(0, 3) = 0.0;
  return frame(s) * local;
}

void RouteMap::warp(vtkPolyData* data) const {
  if (!route_ || !data || !data->GetPoints()) return;
  vtkPoints* points = data->GetPoints();
  vtkDataArray* normals = data->GetPointData() ? data->GetPointData()->GetNormals() : nullptr;
  track::TrackFrame f = route_->frameAt(0.0);
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) {
    double p[3];
    points->GetPoint(i, p);
    if (p[0] != f.s) f = route_->frameAt(p[0]);  // the points of one station share their s
    const Eigen::Vector3d world = f.origin + f.A_inertial_local * Eigen::Vector3d(0.0, p[1], p[2]);
    points->SetPoint(i, world.data());
    if (normals) {
      double n[3];
      normals->GetTuple(i, n);
      const Eigen::Vector3d turned = f.A_inertial_local * Eigen::Vector3d(n[0], n[1], n[2]);
      normals->SetTuple(i, turned.data());
    }
  }
  points->Modified();
  if (normals) normals->Modified();
}

}  // namespace railflex::scene
