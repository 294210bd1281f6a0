#pragma once
// Profile importers. Each converts its format's convention to the internal one (docs/profiles.md) and
// reports bad input as railflex::InputError naming the file and line.
//   Simpack .prw (wheel) / .prr (rail): header options applied in Simpack's order (1 min point distance,
//     2 shift, 3 rotate, 4 bounds, 5 mirror, 6 inversion, 7 units factor); Simpack's processed frame has y
//     outward and z downward, so internal z = -z.
//   MiniProf .ban (rail): X positive toward the gauge side, Y downward, mm: y = -X, z = -Y.
//   Text / CSV (.txt, .csv, .dat, others): two columns y, z in mm in the internal convention (y outward,
//     z up); options can mirror or flip them.
#include <string>

#include "core/profile/profile.h"

namespace railflex::profile {

struct TableOptions {
  double units_per_metre = 1000.0;  // file length unit: mm
  bool mirror_y = false;            // y -> -y
  bool flip_z = false;              // z -> -z (file has z downward)
};

Profile readSimpackProfile(const std::string& path);
Profile readMiniProfProfile(const std::string& path, ProfileSide side = ProfileSide::Rail);
Profile readTableProfile(const std::string& path, ProfileSide side, const TableOptions& options = {});

// By extension: .prw -> wheel (Simpack), .prr -> rail (Simpack), .ban -> MiniProf, anything else -> table.
Profile readProfileFile(const std::string& path, ProfileSide side_for_tables);

// Writers. Each writes atomically (temporary file, then rename) and throws SystemError when it cannot.
// Reading the written file gives back the same points (to the 1e-9 mm printed precision) and, for Simpack
// and MiniProf, the same file_map (so y_wheel / y_rail output keeps the coordinates of the original file).

// Two-column text table y z in the internal convention (y outward, z up), in mm unless told otherwise.
void writeTableProfile(const Profile& p, const std::string& path, double units_per_metre = 1000.0);

// Simpack .prw / .prr: header type from the profile side (1 wheel, 0 rail), points in mm with z downward,
// shift.y / mirror.y chosen so that the file's lateral coordinate is the profile's file_map one.
void writeSimpackProfile(const Profile& p, const std::string& path);

// MiniProf .ban: X toward the gauge side, Y downward, mm; XOffset carries file_map.offset when the
// profile's file coordinate is MiniProf-oriented (file_map.sign = -1).
void writeMiniProfProfile(const Profile& p, const std::string& path);

// By extension, as readProfileFile: .prw / .prr -> Simpack, .ban -> MiniProf, anything else -> table.
void writeProfileFile(const Profile& p, const std::string& path, double table_units_per_metre = 1000.0);

}  // namespace railflex::profile
