#include "ui/widgets/track_document.h"

#include <QRegularExpression>

#include "core/track/track_schema.h"
#include "ui/widgets/property_editor.h"

namespace railflex::widgets {

TrackDocument::TrackDocument(QObject* parent) : JsonDocument(parent) {
  validate();
}

void TrackDocument::reset(nlohmann::json track, std::filesystem::path base_dir) {
  replace(track.is_object() ? std::move(track) : nlohmann::json::object());
  base_dir_ = std::move(base_dir);
  validate();
  emit changed();
}

nlohmann::json TrackDocument::elements() const {
  const nlohmann::json e = value("/route/elements");
  return e.is_array() ? e : nlohmann::json::array();
}

void TrackDocument::applied(const std::string&) {
  validate();
  emit changed();
  emit edited();
}

void TrackDocument::validate() {
  issues_.clear();
  description_.reset();
  try {
    // A scenario's track without a route runs on a straight of its length; the editor reads it the same way
    // (an empty route table until elements are added).
    description_ = track::readTrack(track::withScenarioRoute(document_), base_dir_, "track");
  } catch (const InputError& e) {
    issues_ = e.issues();
  } catch (const std::exception& e) {
    issues_.push_back(Issue{"track", "", e.what()});
  }
}

QString describeTrackPointer(const nlohmann::json& track, const std::string& pointer) {
  static const QRegularExpression element("^/route/elements/(\\d+)(?:/([a-z_]+))?");
  const auto m = element.match(QString::fromStdString(pointer));
  if (m.hasMatch()) {
    const int row = m.captured(1).toInt();
    QString type;
    const nlohmann::json::json_pointer p("/route/elements/" + std::to_string(row) + "/type");
    if (track.contains(p) && track.at(p).is_string()) type = QString::fromStdString(track.at(p).get<std::string>());
    QString text = QObject::tr("Row %1").arg(row + 1);
    if (!type.isEmpty()) text += " (" + type + ")";
    if (!m.captured(2).isEmpty()) text += ", " + fieldTitle(m.captured(2).toStdString());
    return text;
  }
  QStringList parts;
  for (const QString& part : QString::fromStdString(pointer).split('/', Qt::SkipEmptyParts))
    parts << fieldTitle(part.toStdString());
  return parts.isEmpty() ? QObject::tr("Track") : parts.join(" > ");
}

}  // namespace railflex::widgets
