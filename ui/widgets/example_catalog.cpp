#include "ui/widgets/example_catalog.h"

#include <algorithm>
#include <fstream>

#include <nlohmann/json.hpp>

#include <QDir>
#include <QFileInfo>

namespace railflex::widgets {

QString findExamplesFolder(const QString& binary_dir) {
  const QDir bin(binary_dir);
  for (const char* relative : {"../../examples", "../examples", "../share/railflex/examples"}) {
    const QFileInfo folder(bin.filePath(relative));
    if (folder.isDir()) return folder.canonicalFilePath();
  }
  return {};
}

std::vector<ExampleInfo> listExamples(const QString& folder) {
  std::vector<ExampleInfo> examples;
  const QDir dir(folder);
  for (const QFileInfo& file : dir.entryInfoList({"*.json"}, QDir::Files, QDir::Name)) {
    ExampleInfo example{file.absoluteFilePath(), file.completeBaseName(), {}};
    try {
      std::ifstream in(file.absoluteFilePath().toStdString());
      const auto json = nlohmann::json::parse(in);
      if (json.value("format", std::string()) != "railflex-scenario") continue;
      example.name = QString::fromStdString(json.value("name", file.completeBaseName().toStdString()));
      example.description = QString::fromStdString(json.value("description", std::string()));
    } catch (const std::exception& e) {
      example.description = QObject::tr("Cannot be read: %1").arg(e.what());
    }
    examples.push_back(std::move(example));
  }
  return examples;
}

QPixmap examplePicture(const QString& scenario_file) {
  return QPixmap(QString(":/examples/%1.png").arg(QFileInfo(scenario_file).completeBaseName()));
}

}  // namespace railflex::widgets
