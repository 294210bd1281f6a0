// railflex export RESULT.h5 --csv FILE [--channel PATH ...]: CSV export of result channels.
#include <iostream>

#include "app/cli/command.h"
#include "core/base/error.h"
#include "core/results/result_file.h"

namespace railflex::cli {
namespace {

struct Options {
  std::string result;
  std::string csv;
  std::vector<std::string> channels;
  bool list = false;
};

int exportResults(const Options& o) {
  const results::ResultFile file(o.result);
  if (o.list) {
    for (const auto& c : file.channels()) std::cout << c.path << " [" << c.unit << "]  " << c.description << '\n';
    return kOk;
  }
  if (o.csv.empty()) throw InputError(o.result, "--csv", "expected an output file (--csv FILE) or --list");
  for (const auto& p : o.channels) file.channel(p);  // throws for an unknown channel
  results::exportCsv(file, o.channels, o.csv);
  std::cout << "csv: " << o.csv << '\n';
  return kOk;
}

const RegisterCommand registration{"export", "Export result channels of an HDF5 result file to CSV", [](CLI::App& app) {
                                     auto o = std::make_shared<Options>();
                                     app.add_option("RESULT", o->result, "Result file (.h5)")->required();
                                     app.add_option("--csv", o->csv, "CSV file to write");
                                     app.add_option("--channel", o->channels, "Channel path (repeatable; default all)");
                                     app.add_flag("--list", o->list, "List the channels and exit");
                                     return [o] { return exportResults(*o); };
                                   }};

}  // namespace
}  // namespace railflex::cli
