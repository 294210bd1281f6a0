#pragma once
// Wheelset geometry as plain data: the half cross-section (axial y / radial r, body frame with the axle
// along y and the wheelset centre at y = 0) of a symmetric wheelset: a stepped axle (journals, seats,
// body; optional central bore), two equal wheels (hub, web, rim whose running surface is the wheel
// profile) and optional axle-mounted brake discs; plus material and mesh parameters. Read from JSON
// through a declarative schema (the integrator hooks the same schema into the scenario file).
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "core/base/schema.h"
#include "core/fe/material.h"

namespace railflex::fe {

struct AxleSegment {
  std::string name;   // node set of its cylindrical surface, e.g. "journal_left"
  double length = 0;  // [m]
  double radius = 0;  // [m]
};

struct WheelGeometry {
  double tape_distance = 1.5;     // distance between the taping-line planes of the two wheels [m]
  double nominal_radius = 0.46;   // rolling radius at the taping line [m]
  double hub_centre = 0.0;        // axial distance of the hub centre from the wheelset centre [m]
  double hub_width = 0.0;         // [m]
  double hub_radius = 0.0;        // outer radius of the hub [m]
  double web_centre = 0.0;        // axial distance of the web centre from the wheelset centre [m]
  double web_thickness = 0.0;     // [m]
  double rim_inner_radius = 0.0;  // [m]
  // Running surface: (y, z) [m] in the profile frame, y lateral from the taping line, positive towards
  // the flange (the track centre), z radial from the nominal radius, positive outwards (larger radius).
  std::vector<Eigen::Vector2d> profile;
};

struct BrakeDisc {
  double position = 0;      // axial centre y [m] (a disc per entry; give both sides for a symmetric pair)
  double thickness = 0;     // [m]
  double outer_radius = 0;  // [m]
};

struct WheelsetMeshParameters {
  double element_size = 0.02;                             // target edge length in the cross-section [m]
  double d_alpha = 2.0 * 3.14159265358979323846 / 180.0;  // angular step of the revolution [rad]
  double profile_spacing = 0.004;  // profile points closer than this to the previous kept one are skipped [m]
};

struct WheelsetGeometry {
  std::vector<AxleSegment> axle;  // from the left end (y < 0) to the right end
  double bore_radius = 0.0;       // 0: solid axle
  WheelGeometry wheel;
  std::vector<BrakeDisc> brake_discs;
  IsotropicMaterial material;
  WheelsetMeshParameters mesh;

  double axleLength() const;
  double axleRadiusAt(double y) const;  // radius of the segment containing y
};

// Schema of the wheelset geometry object (what follows "wheelset" in a scenario, or a whole file
// with "format": "railflex-wheelset").
const schema::ObjectSpec& wheelsetGeometrySchema();

// Validates `j` against the schema and the geometric consistency rules (wheel on a seat, web inside the
// rim, profile above the rim...), all problems at once with JSON pointers below `pointer`; throws
// InputError naming `file`.
WheelsetGeometry wheelsetGeometryFromJson(const nlohmann::json& j, const std::string& file,
                                          const std::string& pointer = "");

// Reads a wheelset file {"format": "railflex-wheelset", "version": 1, ...}.
WheelsetGeometry readWheelsetFile(const std::filesystem::path& file);

}  // namespace railflex::fe
