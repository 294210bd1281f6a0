#include "core/profile/profile_edit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace railflex::profile {

Profile withPoints(const Profile& p, std::vector<ProfilePoint> points) {
  Profile out(p.side(), std::move(points), p.name());
  out.file_map = p.file_map;
  out.back_face_y = p.back_face_y;
  out.nominal_radius = p.nominal_radius;
  return out;
}

Profile shifted(const Profile& p, double dy, double dz) {
  std::vector<ProfilePoint> pts = p.points();
  for (auto& q : pts) {
    q.y += dy;
    q.z += dz;
  }
  Profile out = withPoints(p, std::move(pts));
  // y_file = sign (y - dy) + offset for the moved point y.
  out.file_map.offset = p.file_map.offset - p.file_map.sign * dy;
  if (p.back_face_y) out.back_face_y = *p.back_face_y + dy;
  return out;
}

Profile scaled(const Profile& p, double factor) {
  if (!(factor > 0) || !std::isfinite(factor)) throw std::invalid_argument("scale factor must be positive");
  std::vector<ProfilePoint> pts = p.points();
  for (auto& q : pts) {
    q.y *= factor;
    q.z *= factor;
  }
  Profile out = withPoints(p, std::move(pts));
  out.file_map.offset = p.file_map.offset * factor;
  if (p.back_face_y) out.back_face_y = *p.back_face_y * factor;
  return out;
}

Profile smoothed(const Profile& p, double lambda) {
  if (!(lambda >= 0) || !std::isfinite(lambda)) throw std::invalid_argument("smoothing must be >= 0");
  const Profile spline(p.side(), p.points(), p.name(), lambda);
  std::vector<ProfilePoint> pts;
  pts.reserve(p.points().size());
  double t = 0;
  for (size_t i = 0; i < p.points().size(); ++i) {
    if (i > 0) t += std::hypot(p.points()[i].y - p.points()[i - 1].y, p.points()[i].z - p.points()[i - 1].z);
    pts.push_back(spline.pointAt(t));
  }
  // The end points stay where they were: the profile's extent (and its back face) is not smoothing's business.
  pts.front() = p.points().front();
  pts.back() = p.points().back();
  return withPoints(p, std::move(pts));
}

double largestPointMove(const Profile& a, const Profile& b) {
  if (a.points().size() != b.points().size()) return std::nan("");
  double worst = 0;
  for (size_t i = 0; i < a.points().size(); ++i)
    worst = std::max(worst, std::hypot(a.points()[i].y - b.points()[i].y, a.points()[i].z - b.points()[i].z));
  return worst;
}

}  // namespace railflex::profile
