#pragma once
// The wheelset model being edited in the wheelset editor: a JSON object following
// fe::wheelsetGeometrySchema() (a railflex-wheelset file) with undo (json_document.h), validated by
// fe::wheelsetGeometryFromJson after every change.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/base/error.h"
#include "core/fe/wheelset_geometry.h"
#include "ui/widgets/json_document.h"

namespace railflex::widgets {

class WheelsetDocument : public JsonDocument {
  Q_OBJECT
 public:
  explicit WheelsetDocument(QObject* parent = nullptr);

  // Replaces the wheelset (clears the undo history).
  void reset(nlohmann::json wheelset);

  // The problems of the current wheelset (JSON pointers below the document root); empty when valid.
  const std::vector<Issue>& issues() const { return issues_; }
  // The validated geometry, or nullopt while it has problems.
  const std::optional<fe::WheelsetGeometry>& geometry() const { return geometry_; }

  // The paper-size wheelset (bench_fe_wheelset.cpp: axle 2.14 m with journals, collars, seats, body;
  // wheels of 0.46 m nominal radius on a 1.5 m tape distance) with an S1002 running surface sampled
  // every 2.5 mm, a coarse mesh (element size 0.03 m, 5 deg step) so that it meshes in seconds.
  static nlohmann::json defaultWheelset();
  // Running-surface points {"unit": "mm", "points": [...]} in the wheelset profile frame (y towards the
  // flange, z radially outward) from a wheel profile in the internal frame (docs/profiles.md), thinned
  // to points at least `spacing` [m] apart.
  static nlohmann::json profileJson(const std::vector<Eigen::Vector2d>& internal_points, double spacing);

 signals:
  // After every change (edit, undo, redo, reset); the validation is up to date.
  void changed();

 private:
  void applied(const std::string& pointer) override;
  void validate();

  std::vector<Issue> issues_;
  std::optional<fe::WheelsetGeometry> geometry_;
};

// "Wheel > Rim inner radius" for "/wheel/rim_inner_radius", "Axle > Segments 2 > Radius" for
// "/axle/segments/1/radius".
QString describeWheelsetPointer(const std::string& pointer);

}  // namespace railflex::widgets
