#include "ui/widgets/wheelset_document.h"

#include <cmath>
#include <numbers>

#include <QStringList>

#include "core/profile/standard_profiles.h"
#include "ui/widgets/property_editor.h"

namespace railflex::widgets {

using Json = nlohmann::json;

WheelsetDocument::WheelsetDocument(QObject* parent) : JsonDocument(parent) {
  validate();
}

void WheelsetDocument::reset(Json wheelset) {
  replace(wheelset.is_object() ? std::move(wheelset) : Json::object());
  validate();
  emit changed();
}

void WheelsetDocument::applied(const std::string&) {
  validate();
  emit changed();
}

void WheelsetDocument::validate() {
  issues_.clear();
  geometry_.reset();
  try {
    geometry_ = fe::wheelsetGeometryFromJson(document_, "wheelset");
  } catch (const InputError& e) {
    issues_ = e.issues();
  } catch (const std::exception& e) {
    issues_.push_back(Issue{"wheelset", "", e.what()});
  }
}

Json WheelsetDocument::profileJson(const std::vector<Eigen::Vector2d>& internal_points, double spacing) {
  // Internal frame: y outward (field side), z up; wheelset frame: y towards the flange, z radially
  // outward, so both flip, and the order reverses to run from the field side to the flange.
  Json points = Json::array();
  Eigen::Vector2d last(1e9, 1e9);
  for (auto it = internal_points.rbegin(); it != internal_points.rend(); ++it) {
    const Eigen::Vector2d p(-it->x(), -it->y());
    const bool is_last = std::next(it) == internal_points.rend();
    if ((p - last).norm() < spacing && !is_last) continue;
    if (!points.empty() && !(p.x() > last.x())) continue;
    points.push_back({{"y", std::round(p.x() * 1e6) / 1e3}, {"z", std::round(p.y() * 1e6) / 1e3}});
    last = p;
  }
  return {{"unit", "mm"}, {"points", points}};
}

Json WheelsetDocument::defaultWheelset() {
  std::vector<Eigen::Vector2d> s1002;
  for (double s = 60.0; s >= -70.0 - 1e-9; s -= 2.5) s1002.emplace_back(1e-3 * s, -1e-3 * profile::s1002F(s));
  std::reverse(s1002.begin(), s1002.end());  // internal order: increasing y
  const auto segment = [](const char* name, double length, double radius) {
    return Json{{"name", name}, {"length", length}, {"radius", radius}};
  };
  return {{"format", "railflex-wheelset"},
          {"version", 1},
          {"axle",
           {{"bore_radius", 0.0},
            {"segments",
             {segment("journal_left", 0.2, 0.065), segment("collar_left", 0.05, 0.08), segment("seat_left", 0.2, 0.095),
              segment("body", 1.24, 0.085), segment("seat_right", 0.2, 0.095), segment("collar_right", 0.05, 0.08),
              segment("journal_right", 0.2, 0.065)}}}},
          {"wheel",
           {{"tape_distance", 1.5},
            {"nominal_radius", 0.46},
            {"hub", {{"centre", 0.72}, {"width", 0.18}, {"radius", 0.13}}},
            {"web", {{"centre", 0.73}, {"thickness", 0.03}}},
            {"rim_inner_radius", 0.40},
            {"profile", profileJson(s1002, 0.0)}}},
          {"brake_discs", Json::array()},
          {"material", {{"E", 2.1e11}, {"nu", 0.3}, {"rho", 7850.0}}},
          {"mesh", {{"element_size", 0.03}, {"d_alpha", 5.0 * std::numbers::pi / 180.0}, {"profile_spacing", 0.004}}}};
}

QString describeWheelsetPointer(const std::string& pointer) {
  QStringList parts;
  for (const QString& part : QString::fromStdString(pointer).split('/', Qt::SkipEmptyParts)) {
    bool is_index = false;
    const int index = part.toInt(&is_index);
    if (is_index && !parts.isEmpty())
      parts.last() += QString(" %1").arg(index + 1);
    else
      parts << fieldTitle(part.toStdString());
  }
  return parts.isEmpty() ? QObject::tr("Wheelset") : parts.join(" > ");
}

}  // namespace railflex::widgets
