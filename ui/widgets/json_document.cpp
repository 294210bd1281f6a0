#include "ui/widgets/json_document.h"

#include <QUndoCommand>

namespace railflex::widgets {

namespace {

// One edit of the document: the value at `pointer` before and after.
class SetValueCommand : public QUndoCommand {
 public:
  SetValueCommand(JsonDocument* document, std::string pointer, nlohmann::json before, nlohmann::json after,
                  const QString& label)
      : QUndoCommand(label),
        document_(document),
        pointer_(std::move(pointer)),
        before_(std::move(before)),
        after_(std::move(after)) {}
  void undo() override { document_->apply(pointer_, before_); }
  void redo() override { document_->apply(pointer_, after_); }

 private:
  JsonDocument* document_;
  std::string pointer_;
  nlohmann::json before_, after_;
};

}  // namespace

JsonDocument::JsonDocument(QObject* parent) : QObject(parent) {}

void JsonDocument::replace(nlohmann::json document) {
  document_ = std::move(document);
  undo_.clear();
  undo_.setClean();
}

nlohmann::json JsonDocument::value(const std::string& pointer) const {
  const nlohmann::json::json_pointer p(pointer);
  return document_.contains(p) ? document_.at(p) : nlohmann::json();
}

void JsonDocument::edit(const std::string& pointer, const nlohmann::json& new_value, const QString& label) {
  const nlohmann::json old_value = value(pointer);
  if (old_value == new_value) return;
  undo_.push(new SetValueCommand(this, pointer, old_value, new_value, label));
}

void JsonDocument::apply(const std::string& pointer, const nlohmann::json& v) {
  const nlohmann::json::json_pointer p(pointer);
  if (v.is_null()) {
    if (document_.contains(p)) {
      auto& parent = document_.at(p.parent_pointer());
      if (parent.is_object()) parent.erase(p.back());
    }
  } else {
    document_[p] = v;
  }
  applied(pointer);
}

}  // namespace railflex::widgets
