#include "core/profile/profile_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "core/base/error.h"

namespace railflex::profile {
namespace {

struct RawPoint {
  double y, z;
  int line;
};

std::string lineRef(int line) {
  return fmt::format("line {}", line);
}

std::ifstream openOrThrow(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the profile file (does it exist and is it readable?)");
  return in;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// Parses up to `want` numbers separated by blanks, commas, semicolons or tabs. Returns the count parsed;
// sets `bad` to true when a token is not a number.
int parseNumbers(const std::string& text, double* out, int want, bool& bad) {
  std::string s = text;
  for (char& c : s)
    if (c == ',' || c == ';' || c == '\t') c = ' ';
  std::istringstream ss(s);
  std::string token;
  int n = 0;
  bad = false;
  while (ss >> token) {
    if (n == want) break;
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0') {
      bad = true;
      return n;
    }
    out[n++] = v;
  }
  return n;
}

// Common checks and conversion into a Profile; points are in internal orientation and metres.
Profile finish(const std::string& path, ProfileSide side, std::vector<RawPoint> pts, double smoothing,
               FileLateralMap map, std::vector<std::string> warnings) {
  IssueList issues(path);
  for (const auto& p : pts)
    if (!std::isfinite(p.y) || !std::isfinite(p.z)) issues.add(lineRef(p.line), "coordinate is not a finite number");
  issues.throwIfAny();
  if (pts.size() < 4)
    throw InputError(path, "", fmt::format("a profile needs at least 4 points, the file has {}", pts.size()));
  // Order: the formats list points along the surface; internally y increases.
  if (pts.front().y > pts.back().y) std::reverse(pts.begin(), pts.end());
  std::vector<ProfilePoint> out;
  out.reserve(pts.size());
  int prev_line = 0;
  for (const auto& p : pts) {
    if (!out.empty()) {
      const double dy = p.y - out.back().y;
      if (std::abs(dy) < 1e-12 && std::abs(p.z - out.back().z) < 1e-12) {
        warnings.push_back(fmt::format("{}: duplicate point dropped", lineRef(p.line)));
        continue;
      }
      if (dy <= 0.0)
        issues.add(lineRef(p.line),
                   fmt::format("points must be ordered monotonically in y (the profile may not turn back or "
                               "intersect itself); y = {:.6g} does not continue the order of line {}",
                               p.y, prev_line));
    }
    out.push_back({p.y, p.z});
    prev_line = p.line;
  }
  issues.throwIfAny();
  // The height as the width below: a stray point far off (z = 1e200 mm) also leaves the arc length of the
  // spline without resolution for the points after it.
  const auto [low, high] =
      std::minmax_element(pts.begin(), pts.end(), [](const RawPoint& a, const RawPoint& b) { return a.z < b.z; });
  if (high->z - low->z > 0.5)
    throw InputError(path, lineRef(std::abs(high->z) > std::abs(low->z) ? high->line : low->line),
                     fmt::format("profile height {:.6g} m (z from {:.6g} m at {} to {:.6g} m at {}) is implausible for "
                                 "a wheel or rail (expected at most 0.5 m): wrong length units or a stray point?",
                                 high->z - low->z, low->z, lineRef(low->line), high->z, lineRef(high->line)));
  const double width = out.back().y - out.front().y;
  if (width < 0.01 || width > 0.5)
    throw InputError(path, "",
                     fmt::format("profile width {:.6g} m is implausible for a wheel or rail (expected 0.01 .. 0.5 m): "
                                 "wrong length units?",
                                 width));
  Profile prof(side, std::move(out), std::filesystem::path(path).filename().string(), smoothing);
  prof.file_map = map;
  prof.warnings = std::move(warnings);
  return prof;
}

}  // namespace

Profile readSimpackProfile(const std::string& path) {
  std::ifstream in = openOrThrow(path);
  std::string line;
  int line_no = 0;
  enum class Block { None, Header, Spline, Points } block = Block::None;
  int type = -1;
  double smooth = 0, dist_min = 0, shift_y = 0, shift_z = 0, rotate = 0;
  double by_min = 1, by_max = 0, bz_min = 1, bz_max = 0, len_f = 1.0, ang_f = 1.0;
  int mirror_y = 0, mirror_z = 0, inversion = 0;
  std::vector<RawPoint> raw;
  bool saw_points = false, saw_end = false;
  IssueList issues(path);
  while (std::getline(in, line)) {
    ++line_no;
    std::string text = line;
    if (const auto bang = text.find('!'); bang != std::string::npos) text = text.substr(0, bang);
    text = trim(text);
    if (text.empty()) continue;
    const std::string key_line = lower(text);
    if (key_line == "header.begin") {
      block = Block::Header;
      continue;
    }
    if (key_line == "header.end" || key_line == "spline.end") {
      block = Block::None;
      continue;
    }
    if (key_line == "spline.begin") {
      block = Block::Spline;
      continue;
    }
    if (key_line == "point.begin") {
      block = Block::Points;
      saw_points = true;
      continue;
    }
    if (key_line == "point.end") {
      block = Block::Spline;
      saw_end = true;
      continue;
    }
    if (block == Block::Points) {
      double v[3];
      bool bad = false;
      const int n = parseNumbers(text, v, 3, bad);
      if (bad || n < 2) {
        issues.add(lineRef(line_no), "expected a profile point: two numbers y z (and an optional weight)");
        continue;
      }
      raw.push_back({v[0], v[1], line_no});
      continue;
    }
    const auto eq = text.find('=');
    if (eq == std::string::npos) {
      issues.add(lineRef(line_no),
                 "expected 'key = value' or a block keyword (header.begin, spline.begin, point.begin)");
      continue;
    }
    const std::string key = lower(trim(text.substr(0, eq)));
    const std::string value = trim(text.substr(eq + 1));
    auto number = [&](double& target) {
      char* end = nullptr;
      const double v = std::strtod(value.c_str(), &end);
      if (end == value.c_str() || !std::isfinite(v))
        issues.add(lineRef(line_no), fmt::format("'{}' must be a number, got '{}'", key, value));
      else
        target = v;
    };
    // Flags and the type are compared as numbers before they become ints: 1e300 has no int.
    auto flag = [&](int& target) {
      double v = 0;
      number(v);
      if (v != 0.0 && v != 1.0)
        issues.add(lineRef(line_no), fmt::format("'{}' must be 0 or 1", key));
      else
        target = static_cast<int>(v);
    };
    if (block == Block::Header) {
      if (key == "type") {
        double v = -1;
        number(v);
        type = v == 0.0 || v == 1.0 ? static_cast<int>(v) : -2;  // -2: given, but neither
        if (type == -2) issues.add(lineRef(line_no), "header 'type' must be 0 (rail) or 1 (wheel)");
      }
      continue;  // version and other header fields are informative
    }
    if (key == "approx.smooth")
      number(smooth);
    else if (key == "point.dist.min")
      number(dist_min);
    else if (key == "shift.y")
      number(shift_y);
    else if (key == "shift.z")
      number(shift_z);
    else if (key == "rotate")
      number(rotate);
    else if (key == "bound.y.min")
      number(by_min);
    else if (key == "bound.y.max")
      number(by_max);
    else if (key == "bound.z.min")
      number(bz_min);
    else if (key == "bound.z.max")
      number(bz_max);
    else if (key == "mirror.y")
      flag(mirror_y);
    else if (key == "mirror.z")
      flag(mirror_z);
    else if (key == "inversion")
      flag(inversion);
    else if (key == "units.len.f") {
      number(len_f);
      if (!(len_f > 0)) issues.add(lineRef(line_no), "'units.len.f' must be positive (file units per metre)");
    } else if (key == "units.ang.f")
      number(ang_f);
    // file, file.mtime, comment, type (spline) and unknown keys are informative only
  }
  if (!saw_points)
    issues.add("", "no 'point.begin' block: not a Simpack profile?");
  else if (!saw_end)
    issues.add(lineRef(line_no), "'point.end' missing: file truncated?");
  if (type == -1) issues.add("", "header 'type' (0 = rail, 1 = wheel) missing");
  issues.throwIfAny();

  // Simpack processing order 1..7 (the numbers in the file's comments).
  std::vector<std::string> warnings;
  std::vector<RawPoint> pts;
  for (const auto& p : raw) {  // 1: minimum point distance
    if (!pts.empty() && dist_min > 0 && std::hypot(p.y - pts.back().y, p.z - pts.back().z) < dist_min) continue;
    pts.push_back(p);
  }
  const double rot = rotate / ang_f;
  for (auto& p : pts) {  // 2: shift, 3: rotate about x
    const double y = p.y + shift_y, z = p.z + shift_z;
    p.y = std::cos(rot) * y - std::sin(rot) * z;
    p.z = std::sin(rot) * y + std::cos(rot) * z;
  }
  if (by_min < by_max || bz_min < bz_max) {  // 4: bounds (active only when min < max)
    std::vector<RawPoint> kept;
    for (const auto& p : pts) {
      if (by_min < by_max && (p.y < by_min || p.y > by_max)) continue;
      if (bz_min < bz_max && (p.z < bz_min || p.z > bz_max)) continue;
      kept.push_back(p);
    }
    pts = std::move(kept);
  }
  for (auto& p : pts) {  // 5: mirror
    if (mirror_y) p.y = -p.y;
    if (mirror_z) p.z = -p.z;
  }
  if (inversion) std::reverse(pts.begin(), pts.end());  // 6: inversion of order
  for (auto& p : pts) {  // 7: units, and Simpack's z-down frame to the internal z-up frame
    p.y /= len_f;
    p.z = -p.z / len_f;
  }
  if (smooth > 0) warnings.push_back("approx.smooth > 0: smoothing spline applied");
  if (rotate != 0) warnings.push_back("rotate != 0: y_wheel/y_rail output ignores the rotation");
  // Internal y = (mirror ? -1 : 1) (y_file + shift_y) / len_f, so y_file [m] = sign y - shift_y / len_f.
  const FileLateralMap map{mirror_y ? -1.0 : 1.0, -shift_y / len_f};
  const ProfileSide side = type == 1 ? ProfileSide::Wheel : ProfileSide::Rail;
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  if ((ext == ".prw" && side != ProfileSide::Wheel) || (ext == ".prr" && side != ProfileSide::Rail))
    warnings.push_back("header 'type' disagrees with the file extension; the header is used");
  // Simpack's smoothing value is in length units^3 of the file; convert to m^3.
  return finish(path, side, std::move(pts), smooth / (len_f * len_f * len_f), map, std::move(warnings));
}

Profile readMiniProfProfile(const std::string& path, ProfileSide side) {
  std::ifstream in = openOrThrow(path);
  std::string line;
  int line_no = 0;
  bool in_data = false;
  double x_offset = 0, y_offset = 0;
  long declared = -1;
  std::vector<RawPoint> pts;
  IssueList issues(path);
  while (std::getline(in, line)) {
    ++line_no;
    std::string text = trim(line);
    if (!in_data) {
      if (text.empty()) {
        in_data = true;  // a blank line ends the key=value header
        continue;
      }
      const auto eq = text.find('=');
      if (eq == std::string::npos) {
        // No header at all: data starts here.
        in_data = true;
      } else {
        const std::string key = lower(trim(text.substr(0, eq)));
        const std::string value = trim(text.substr(eq + 1));
        auto offset = [&](double& target) {
          char* end = nullptr;
          const double v = std::strtod(value.c_str(), &end);
          if (end == value.c_str() || *end != '\0' || !std::isfinite(v))
            issues.add(lineRef(line_no), fmt::format("'{}' must be a finite number in mm, got '{}'", key, value));
          else
            target = v;
        };
        if (key == "xoffset") offset(x_offset);
        if (key == "yoffset") offset(y_offset);
        if (key == "xypoints") declared = std::strtol(value.c_str(), nullptr, 10);
        continue;
      }
    }
    if (text.empty()) continue;
    if (text.front() == '"') text = trim(text.substr(1));  // MiniProf marks points with a leading quote
    double v[2];
    bool bad = false;
    const int n = parseNumbers(text, v, 2, bad);
    if (bad || n < 2) {
      issues.add(lineRef(line_no), "expected a point: two numbers X Y in mm");
      continue;
    }
    pts.push_back({-(v[0] + x_offset) * 1e-3, -(v[1] + y_offset) * 1e-3, line_no});
  }
  issues.throwIfAny();
  std::vector<std::string> warnings;
  if (declared >= 0 && declared != static_cast<long>(pts.size()))
    warnings.push_back(fmt::format("header XYPoints = {} but the file has {} points", declared, pts.size()));
  return finish(path, side, std::move(pts), 0.0, {-1.0, -x_offset * 1e-3}, std::move(warnings));
}

Profile readTableProfile(const std::string& path, ProfileSide side, const TableOptions& options) {
  if (!(options.units_per_metre > 0)) throw InputError(path, "", "units per metre must be positive");
  std::ifstream in = openOrThrow(path);
  std::string line;
  int line_no = 0;
  std::vector<RawPoint> pts;
  IssueList issues(path);
  const double sy = options.mirror_y ? -1.0 : 1.0, sz = options.flip_z ? -1.0 : 1.0;
  while (std::getline(in, line)) {
    ++line_no;
    std::string text = line;
    if (const auto hash = text.find('#'); hash != std::string::npos) text = text.substr(0, hash);
    text = trim(text);
    if (text.empty()) continue;
    double v[2];
    bool bad = false;
    const int n = parseNumbers(text, v, 2, bad);
    if ((bad || n < 2) && pts.empty() && issues.empty() && line_no <= 3) continue;  // a column header line
    if (bad || n < 2) {
      issues.add(lineRef(line_no), "expected two numbers (y z in mm) separated by blanks, commas or semicolons");
      continue;
    }
    pts.push_back({sy * v[0] / options.units_per_metre, sz * v[1] / options.units_per_metre, line_no});
  }
  issues.throwIfAny();
  return finish(path, side, std::move(pts), 0.0, {sy, 0.0}, {});
}

Profile readProfileFile(const std::string& path, ProfileSide side_for_tables) {
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  if (ext == ".prw" || ext == ".prr") return readSimpackProfile(path);
  if (ext == ".ban") return readMiniProfProfile(path, side_for_tables);
  return readTableProfile(path, side_for_tables);
}

namespace {

// Writes `fill(out)` to path + ".tmp", then renames it to `path`.
template <class Fill>
void writeAtomically(const std::string& path, Fill fill) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw SystemError("cannot write " + tmp);
    fill(out);
    out.flush();
    if (!out) throw SystemError("write failed: " + tmp);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw SystemError("cannot rename " + tmp + " to " + path);
  }
}

}  // namespace

void writeTableProfile(const Profile& p, const std::string& path, double units_per_metre) {
  if (!(units_per_metre > 0)) throw SystemError("writeTableProfile: units per metre must be positive");
  const char* unit = units_per_metre == 1000.0 ? "mm" : units_per_metre == 1.0 ? "m" : "file units";
  writeAtomically(path, [&](std::ofstream& out) {
    out << "# " << p.name() << ": y z [" << unit << "], RailFlex profile frame (y outward, z up)\n";
    for (const auto& q : p.points())
      out << fmt::format("{:.12g} {:.12g}\n", q.y * units_per_metre, q.z * units_per_metre);
  });
}

void writeSimpackProfile(const Profile& p, const std::string& path) {
  const bool wheel = p.side() == ProfileSide::Wheel;
  const double sign = p.file_map.sign < 0 ? -1.0 : 1.0;
  // Reader: y = mirror (y_file + shift.y) / 1000 and y_file = sign y + offset, so shift.y = -offset [mm].
  const double shift_y = -p.file_map.offset * 1e3;
  writeAtomically(path, [&](std::ofstream& out) {
    out << "! " << p.name() << ", written by RailFlex\n";
    out << "header.begin\n  version = 1\n  type = " << (wheel ? 1 : 0) << "      ! " << (wheel ? "wheel" : "rail")
        << "\nheader.end\n";
    out << "spline.begin\n  approx.smooth = 0.0\n  comment = 'RailFlex'\n";
    out << "  units.len.f = 1000.0   ! mm\n  units.ang.f = 1.0\n";
    out << fmt::format("  shift.y = {:.12g}\n  shift.z = 0.0\n", shift_y == 0.0 ? 0.0 : shift_y);
    out << "  mirror.y = " << (sign < 0 ? 1 : 0) << "\n  mirror.z = 0\n  inversion = 0\n";
    out << "  point.begin        ! y z [mm], z downward\n";
    for (const auto& q : p.points())
      out << fmt::format("    {:.12g} {:.12g}\n", p.file_map.toFile(q.y) * 1e3, q.z == 0.0 ? 0.0 : -q.z * 1e3);
    out << "  point.end\nspline.end\n";
  });
}

void writeMiniProfProfile(const Profile& p, const std::string& path) {
  // Reader: y = -(X + XOffset) / 1000; with the file coordinate y_file = offset - y this is X = 1000 y_file,
  // XOffset = -1000 offset. A profile whose file coordinate is not MiniProf-oriented gets XOffset = 0.
  const bool keep_map = p.file_map.sign < 0;
  const double x_offset = keep_map ? -p.file_map.offset * 1e3 : 0.0;
  writeAtomically(path, [&](std::ofstream& out) {
    out << "Filename=" << std::filesystem::path(path).filename().string() << "\n";
    out << "ProgramName=RailFlex\n";
    out << "XYPoints=" << p.points().size() << "\n";
    out << fmt::format("XOffset={:.6f}\nYOffset=0.0000\nChars=Win\nColumnDef=X,Y\n\n",
                       x_offset == 0.0 ? 0.0 : x_offset);
    for (const auto& q : p.points()) {  // from the gauge side (largest X) outward, as MiniProf writes
      const double x = -q.y * 1e3 - x_offset, y = -q.z * 1e3;
      out << fmt::format("{:.12g} {:.12g}\n", x == 0.0 ? 0.0 : x, y == 0.0 ? 0.0 : y);
    }
  });
}

void writeProfileFile(const Profile& p, const std::string& path, double table_units_per_metre) {
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  if (ext == ".prw" || ext == ".prr")
    writeSimpackProfile(p, path);
  else if (ext == ".ban")
    writeMiniProfProfile(p, path);
  else
    writeTableProfile(p, path, table_units_per_metre);
}

}  // namespace railflex::profile
