#include "ui/widgets/track_document.h"

#include <QRegularExpression>
#include <QUndoCommand>

#include "core/track/track_schema.h"

namespace railflex::widgets {

namespace {

class SetTrackValueCommand : public QUndoCommand {
 public:
  SetTrackValueCommand(TrackDocument* document, std::string pointer, nlohmann::json before, nlohmann::json after,
                       const QString& label)
      : QUndoCommand(label),
        document_(document),
        pointer_(std::move(pointer)),
        before_(std::move(before)),
        after_(std::move(after)) {}
  void undo() override { document_->apply(pointer_, before_); }
  void redo() override { document_->apply(pointer_, after_); }

 private:
  TrackDocument* document_;
  std::string pointer_;
  nlohmann::json before_, after_;
};

QString title(const std::string& key) {
  QString t = QString::fromStdString(key).replace('_', ' ');
  if (!t.isEmpty()) t[0] = t[0].toUpper();
  return t;
}

}  // namespace

TrackDocument::TrackDocument(QObject* parent) : QObject(parent) {
  validate();
}

void TrackDocument::reset(nlohmann::json track, std::filesystem::path base_dir) {
  track_ = track.is_object() ? std::move(track) : nlohmann::json::object();
  base_dir_ = std::move(base_dir);
  undo_.clear();
  undo_.setClean();
  validate();
  emit changed();
}

nlohmann::json TrackDocument::value(const std::string& pointer) const {
  const nlohmann::json::json_pointer p(pointer);
  return track_.contains(p) ? track_.at(p) : nlohmann::json();
}

nlohmann::json TrackDocument::elements() const {
  const nlohmann::json e = value("/route/elements");
  return e.is_array() ? e : nlohmann::json::array();
}

void TrackDocument::edit(const std::string& pointer, const nlohmann::json& new_value, const QString& label) {
  const nlohmann::json before = value(pointer);
  if (before == new_value) return;
  undo_.push(new SetTrackValueCommand(this, pointer, before, new_value, label));
}

void TrackDocument::apply(const std::string& pointer, const nlohmann::json& v) {
  const nlohmann::json::json_pointer p(pointer);
  if (v.is_null()) {
    if (track_.contains(p)) {
      nlohmann::json& parent = track_.at(p.parent_pointer());
      if (parent.is_object()) parent.erase(p.back());
    }
  } else {
    track_[p] = v;
  }
  validate();
  emit changed();
  emit edited();
}

void TrackDocument::validate() {
  issues_.clear();
  description_.reset();
  try {
    description_ = track::readTrack(track_, base_dir_, "track");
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
    if (!m.captured(2).isEmpty()) text += ", " + title(m.captured(2).toStdString());
    return text;
  }
  QStringList parts;
  for (const QString& part : QString::fromStdString(pointer).split('/', Qt::SkipEmptyParts))
    parts << title(part.toStdString());
  return parts.isEmpty() ? QObject::tr("Track") : parts.join(" > ");
}

}  // namespace railflex::widgets
