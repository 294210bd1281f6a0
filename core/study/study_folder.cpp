#include "core/study/study_folder.h"

#include <hdf5.h>

#include <cmath>
#include <fstream>
#include <limits>

#include <fmt/format.h>

#include "core/base/json_file.h"
#include "core/results/result_file.h"
#include "core/study/quantity.h"

namespace railflex::study {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

fs::path planFile(const fs::path& dir) {
  return dir / "plan.json";
}
fs::path variantsFile(const fs::path& dir) {
  return dir / "variants.json";
}

json planHeader(const Plan& plan) {
  json quantities = json::array();
  for (const auto& q : plan.quantities) quantities.push_back(toJson(q));
  return {{"format", kPlanFormat},
          {"version", 1},
          {"study_file", fs::absolute(plan.study_file).lexically_normal().string()},
          {"scenario_file", plan.scenario_file.string()},
          {"scenario", plan.scenario},
          {"pointers", plan.pointers},
          {"quantities", quantities},
          {"variant_count", plan.variant_count}};
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return quoted + "\"";
}

std::string csvValue(const json& value) {
  if (value.is_string()) return csvField(value.get<std::string>());
  if (value.is_number_float()) return fmt::format("{}", value.get<double>());
  return csvField(value.dump());
}

// HDF5 writing: every failure is a SystemError naming the file.
struct H5Writer {
  hid_t fid = -1;
  std::string file;
  void check(bool ok, const std::string& what) const {
    if (!ok) throw SystemError(fmt::format("{}: cannot write {} (HDF5)", file, what));
  }
  void doubles(const std::string& path, const std::vector<double>& values) const {
    const hsize_t n = values.size();
    hid_t space = H5Screate_simple(1, &n, nullptr);
    hid_t d = H5Dcreate2(fid, path.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    check(d >= 0, path);
    const herr_t status =
        values.empty() ? 0 : H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    H5Dclose(d), H5Sclose(space);
    check(status >= 0, path);
  }
  void integers(const std::string& path, const std::vector<long long>& values) const {
    const hsize_t n = values.size();
    hid_t space = H5Screate_simple(1, &n, nullptr);
    hid_t d = H5Dcreate2(fid, path.c_str(), H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    check(d >= 0, path);
    const herr_t status =
        values.empty() ? 0 : H5Dwrite(d, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    H5Dclose(d), H5Sclose(space);
    check(status >= 0, path);
  }
  // Fixed-length strings (h5py reads them as bytes, MATLAB as char arrays).
  hid_t strings(const std::string& path, const std::vector<std::string>& values) const {
    size_t width = 1;
    for (const auto& v : values) width = std::max(width, v.size());
    std::string buffer(width * values.size(), '\0');
    for (size_t i = 0; i < values.size(); ++i) values[i].copy(buffer.data() + i * width, width);
    const hsize_t n = values.size();
    hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, width);
    hid_t space = H5Screate_simple(1, &n, nullptr);
    hid_t d = H5Dcreate2(fid, path.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    check(d >= 0, path);
    const herr_t status = values.empty() ? 0 : H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data());
    H5Sclose(space), H5Tclose(type);
    if (status < 0) H5Dclose(d);
    check(status >= 0, path);
    return d;
  }
  void attribute(const std::string& path, const char* name, const std::string& value) const {
    hid_t obj = H5Oopen(fid, path.c_str(), H5P_DEFAULT);
    hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, std::max<size_t>(1, value.size()));
    hid_t space = H5Screate(H5S_SCALAR);
    hid_t attr = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
    const herr_t status = H5Awrite(attr, type, value.c_str());
    H5Aclose(attr), H5Sclose(space), H5Tclose(type), H5Oclose(obj);
    check(status >= 0, path + " attribute " + name);
  }
  void group(const std::string& path) const {
    hid_t g = H5Gcreate2(fid, path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    check(g >= 0, path);
    H5Gclose(g);
  }
};

}  // namespace

Plan makePlan(const Study& study, std::vector<std::vector<json>> variants) {
  Plan plan;
  plan.study_file = study.file;
  plan.scenario_file = study.scenario_file;
  plan.scenario = study.scenario;
  for (const auto& v : study.variables) plan.pointers.push_back(v.pointer);
  plan.quantities = study.quantities;
  plan.variant_count = variants.size();
  plan.variants = std::move(variants);
  return plan;
}

fs::path runFolder(const fs::path& dir, size_t index) {
  return dir / "runs" / fmt::format("{:04d}", index);
}
fs::path runResultFile(const fs::path& dir, size_t index) {
  return runFolder(dir, index) / "results.h5";
}

void writePlan(const fs::path& dir, const Plan& plan) {
  const json header = planHeader(plan);
  const json variants = plan.variants;
  if (fs::exists(planFile(dir))) {
    json old;
    try {
      old = readJsonFile(planFile(dir));
      if (fs::exists(variantsFile(dir))) old["variants"] = readJsonFile(variantsFile(dir));
    } catch (const InputError&) {
      throw InputError(planFile(dir).string(), "", "a damaged study plan: use another --out folder");
    }
    for (const char* key : {"scenario_file", "scenario", "pointers"})
      if (old.value(key, json()) != header[key])
        throw InputError(planFile(dir).string(), std::string("/") + key,
                         fmt::format("the folder holds another study (its {} differs): use another --out folder, "
                                     "or remove the folder to start this study afresh",
                                     key));
    if (old.value("variants", json()) != variants)
      throw InputError(variantsFile(dir).string(), "",
                       "the folder holds another study (its variants differ): use another --out folder, or remove "
                       "the folder to start this study afresh");
  }
  fs::create_directories(dir / "runs");
  writeJsonFile(variantsFile(dir), variants);
  for (size_t k = 0; k < plan.variants.size(); ++k) {
    json scenario = plan.scenario;
    for (size_t d = 0; d < plan.pointers.size(); ++d)
      scenario[json::json_pointer(plan.pointers[d])] = plan.variants[k][d];
    const fs::path folder = runFolder(dir, k);
    fs::create_directories(folder);
    writeJsonFile(folder / "scenario.json", scenario);
  }
  writeJsonFile(planFile(dir), header);  // last: a folder with a plan has every run's scenario
}

Plan readPlan(const fs::path& dir, bool with_variants) {
  const fs::path file = planFile(dir);
  if (!fs::exists(file))
    throw InputError(dir.string(), "", "not a study folder (no plan.json: railflex study run or submit writes it)");
  const json header = readJsonFile(file);
  IssueList issues(file.string());
  if (!header.is_object() || header.value("format", json()) != kPlanFormat) {
    issues.add("/format", fmt::format("expected \"{}\"", kPlanFormat));
    issues.throwIfAny();
  }
  Plan plan;
  try {
    plan.study_file = header.at("study_file").get<std::string>();
    plan.scenario_file = header.at("scenario_file").get<std::string>();
    plan.scenario = header.at("scenario");
    plan.pointers = header.at("pointers").get<std::vector<std::string>>();
    plan.variant_count = header.at("variant_count").get<size_t>();
    const auto& quantities = header.at("quantities");
    for (size_t i = 0; i < quantities.size(); ++i)
      if (auto q = quantityFromJson(quantities[i], fmt::format("/quantities/{}", i), issues))
        plan.quantities.push_back(*q);
  } catch (const nlohmann::json::exception& e) {
    issues.add("", fmt::format("a damaged study plan ({})", e.what()));
  }
  issues.throwIfAny();
  if (with_variants) {
    const json variants = readJsonFile(variantsFile(dir));
    try {
      plan.variants = variants.get<std::vector<std::vector<json>>>();
    } catch (const nlohmann::json::exception& e) {
      throw InputError(variantsFile(dir).string(), "", fmt::format("damaged ({})", e.what()));
    }
    if (plan.variants.size() != plan.variant_count)
      throw InputError(variantsFile(dir).string(), "",
                       fmt::format("{} variants, the plan says {}", plan.variants.size(), plan.variant_count));
  }
  return plan;
}

std::string runStatus(const fs::path& dir, size_t index, std::string* message) {
  // Only /run/status and /run/message (results::ResultFile would also list every channel: a resumed study of
  // 10,000 runs asks this of each).
  const fs::path file = runResultFile(dir, index);
  std::error_code ec;
  if (!fs::exists(file, ec)) return "missing";
  const results::RunStatus run = results::readRunStatus(file);
  if (message) *message = run.status.empty() ? run.problem : run.message;
  return run.status.empty() ? "unreadable" : run.status;
}

namespace {
Table tableOf(const fs::path& dir, bool quantities) {
  const Plan plan = readPlan(dir);
  Table table;
  table.pointers = plan.pointers;
  for (const auto& q : plan.quantities) table.quantity_names.push_back(q.name);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (size_t k = 0; k < plan.variants.size(); ++k) {
    TableRow row;
    row.index = k;
    row.values = plan.variants[k];
    row.quantities.assign(plan.quantities.size(), nan);
    const fs::path file = runResultFile(dir, k);
    std::error_code ec;
    if (!quantities) {
      row.status = runStatus(dir, k, &row.message);
    } else if (!fs::exists(file, ec)) {
      row.status = "missing";
    } else {
      try {
        const results::ResultFile results(file);
        const auto info = results.runInfo();
        row.status = info.status.empty() ? "unreadable" : info.status;
        row.message = info.message;
        if (row.status == "completed" && quantities) row.quantities = evaluateQuantities(results, plan.quantities);
      } catch (const InputError& e) {
        if (row.status.empty()) row.status = "unreadable";
        row.message = e.what();
      }
    }
    if (row.status == "completed")
      ++table.completed;
    else if (row.status == "missing")
      ++table.missing;
    else
      ++table.failed;
    table.rows.push_back(std::move(row));
  }
  return table;
}
}  // namespace

Table collectTable(const fs::path& dir) {
  return tableOf(dir, true);
}
Table statusTable(const fs::path& dir) {
  return tableOf(dir, false);
}

void writeTableCsv(const Table& table, const fs::path& csv) {
  // (Each cell appended on its own: GCC 12 warns falsely about "," + std::string, -Wrestrict.)
  std::string text = "index,status";
  auto cell = [&text](const std::string& value) {
    text += ',';
    text += value;
  };
  for (const auto& p : table.pointers) cell(csvField(p));
  for (const auto& q : table.quantity_names) cell(csvField(q));
  text += ",message\n";
  for (const auto& row : table.rows) {
    text += fmt::format("{},{}", row.index, row.status);
    for (const auto& v : row.values) cell(csvValue(v));
    for (double q : row.quantities) cell(std::isnan(q) ? std::string() : fmt::format("{}", q));
    cell(csvField(row.message));
    text += '\n';
  }
  writeTextFileAtomic(csv, text);
}

void writeTableHdf5(const Table& table, const fs::path& file) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const fs::path temporary = file.string() + ".tmp";
  H5Writer w{H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), temporary.string()};
  if (w.fid < 0) throw SystemError(fmt::format("{}: cannot create the study table", temporary.string()));
  try {
    std::vector<long long> index;
    std::vector<std::string> status, message;
    for (const auto& row : table.rows) {
      index.push_back(static_cast<long long>(row.index));
      status.push_back(row.status);
      message.push_back(row.message);
    }
    w.integers("/index", index);
    H5Dclose(w.strings("/status", status));
    H5Dclose(w.strings("/message", message));
    w.group("/variables");
    for (size_t d = 0; d < table.pointers.size(); ++d) {
      const std::string path = fmt::format("/variables/{}", d);
      bool numeric = true;
      for (const auto& row : table.rows) numeric = numeric && row.values[d].is_number();
      if (numeric) {
        std::vector<double> values;
        for (const auto& row : table.rows) values.push_back(row.values[d].get<double>());
        w.doubles(path, values);
      } else {
        std::vector<std::string> values;
        for (const auto& row : table.rows)
          values.push_back(row.values[d].is_string() ? row.values[d].get<std::string>() : row.values[d].dump());
        H5Dclose(w.strings(path, values));
      }
      w.attribute(path, "pointer", table.pointers[d]);
    }
    w.group("/quantities");
    for (size_t q = 0; q < table.quantity_names.size(); ++q) {
      std::vector<double> values;
      for (const auto& row : table.rows) values.push_back(row.quantities[q]);
      w.doubles("/quantities/" + table.quantity_names[q], values);
    }
  } catch (...) {
    H5Fclose(w.fid);
    fs::remove(temporary);
    throw;
  }
  if (H5Fclose(w.fid) < 0) throw SystemError(fmt::format("{}: cannot close the study table", temporary.string()));
  fs::rename(temporary, file);
}

}  // namespace railflex::study
