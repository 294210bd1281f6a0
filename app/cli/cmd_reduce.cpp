// railflex reduce INPUT --interface NSET[,NSET...] --out FILE.rfmodal: Craig-Bampton reduction.
#include <chrono>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/cli/command.h"
#include "core/base/error.h"
#include "core/fe/import/import_model.h"
#include "core/fe/model_input.h"
#include "core/fe/wheelset_geometry.h"

namespace railflex::cli {
namespace {

struct ReduceOptions {
  std::string input;
  std::string format = "auto";
  std::string units = "m-kg-s";  // of the FE files (fe::io::UnitSystem)
  std::vector<std::string> interface_sets;
  int modes = 0;
  double fmax = 0;
  double damping = 0.01;
  double E = 2.1e11, nu = 0.3, rho = 7850;
  bool material_given = false;
  std::string element = "hex8i";
  std::string mass = "lumped";
  std::string stiffness_matrix, mass_matrix, dof_map;
  std::string out;
  bool force = false;
  bool compare_full = false;
  std::string static_correction = "auto";  // auto: tread for wheelset files, none otherwise
  bool json = false;
};

int runReduce(const ReduceOptions& o) {
  if (o.modes > 0 && o.fmax > 0) throw InputError("", "--modes/--fmax", "give either --modes or --fmax, not both");
  const auto t0 = std::chrono::steady_clock::now();
  fe::ReductionInputs in;
  in.material = {o.E, o.nu, o.rho};
  in.assembly.formulation = o.element == "hex8" ? fe::HexFormulation::Standard : fe::HexFormulation::Incompatible;
  in.assembly.mass = o.mass == "consistent" ? fe::MassType::Consistent : fe::MassType::Lumped;
  const bool is_wheelset =
      o.format == "wheelset" || (o.format == "auto" && std::filesystem::path(o.input).extension() == ".json");
  std::string hashes = fe::hashFile(o.input);
  if (is_wheelset) {
    if (!o.stiffness_matrix.empty() || !o.mass_matrix.empty())
      throw InputError(o.input, "--stiffness-matrix/--mass-matrix", "matrices need an FE mesh file");
    if (o.units != "m-kg-s")
      throw InputError(o.input, "--units", "a wheelset file is in SI (m-kg-s); --units applies to FE files");
    in.mesh = fe::loadMesh(o.input, o.format);
    if (!o.material_given) in.material = fe::readWheelsetFile(o.input).material;
  } else {
    fe::io::ImportRequest req;
    req.mesh = o.input;
    req.format = o.format;
    req.units = fe::io::parseUnitSystem(o.units, o.input, "--units");
    req.stiffness = o.stiffness_matrix;
    req.mass = o.mass_matrix;
    req.dof_map = o.dof_map;
    auto model = fe::io::importModel(req);
    for (const auto& w : model.warnings) std::cerr << "warning: " << w << '\n';
    if (!o.material_given && model.material) in.material = *model.material;
    if (model.fixedCount() > 0)
      throw InputError(o.stiffness_matrix, "",
                       fmt::format("the imported matrices hold {} DOFs fixed; Craig-Bampton needs the free body's "
                                   "matrices (export them without boundary conditions)",
                                   model.fixedCount()));
    if (model.hasStiffness() || model.hasMass())
      in.matrices = fe::io::analysisMatrices(model, in.material, in.assembly);
    for (size_t i = 1; i < model.files.size(); ++i) hashes += fe::hashFile(model.files[i]);
    in.mesh = std::move(model.mesh);
    in.units = fe::io::toString(req.units);
  }
  in.cb.interface_sets = o.interface_sets;
  in.cb.fixed_interface_modes = o.modes > 0 ? o.modes : 20;
  in.cb.fmax = o.fmax;
  in.cb.damping_ratio = o.damping;
  in.cb.compare_full_model = o.compare_full;
  in.cb.static_correction = o.static_correction == "auto"
                                ? (is_wheelset ? fe::StaticCorrection::Tread : fe::StaticCorrection::None)
                                : fe::parseStaticCorrection(o.static_correction, "--static-correction");
  if (in.cb.static_correction != fe::StaticCorrection::None && in.mesh.revolved.profile_sizes.empty())
    throw InputError(o.input, "--static-correction",
                     "the tread correction needs a revolved wheelset mesh with running surfaces (a wheelset .json "
                     "file); use --static-correction none for this mesh");
  in.source = o.input;
  in.source_hash = fe::hashText(hashes);
  fe::ModalBody body;
  const bool reused = fe::reduceOrReuse(in, o.out, body, o.force);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto prov = nlohmann::json::parse(body.provenance.empty() ? "{}" : body.provenance, nullptr, false);
  if (o.json) {
    nlohmann::json j;
    j["frequencies"] =
        std::vector<double>(body.frequencies_hz.data(), body.frequencies_hz.data() + body.frequencies_hz.size());
    j["modes"] = body.H.cols();
    j["nodes"] = body.mesh.nodeCount();
    j["elements"] = body.mesh.elementCount();
    j["dofs"] = body.mesh.dofCount();
    j["mass"] = body.mass;
    j["reused"] = reused;
    j["input_hash"] = body.input_hash;
    j["seconds"] = seconds;
    j["static_correction"] = body.static_correction;
    j["correction_vectors"] = body.correction_vectors;
    if (prov.is_object() && prov.contains("full_model_hz")) j["full_model_frequencies"] = prov["full_model_hz"];
    if (prov.is_object() && prov.contains("seconds")) j["step_seconds"] = prov["seconds"];
    std::cout << j.dump(2) << '\n';
    return kOk;
  }
  std::cout << fmt::format("{}: {} nodes, {} elements, {} DOFs, mass {:.2f} kg\n", o.input, body.mesh.nodeCount(),
                           body.mesh.elementCount(), body.mesh.dofCount(), body.mass);
  std::cout << fmt::format("{} {} ({} modes) in {:.1f} s\n", reused ? "reused" : "wrote", o.out, body.H.cols(),
                           seconds);
  if (body.static_correction != "none")
    std::cout << fmt::format("static correction {}: {} residual attachment vectors among the modes\n",
                             body.static_correction, body.correction_vectors);
  std::cout << " mode   frequency [Hz]   full model [Hz]\n";
  std::vector<double> full;
  if (prov.is_object() && prov.contains("full_model_hz")) full = prov["full_model_hz"].get<std::vector<double>>();
  for (int i = 0; i < body.frequencies_hz.size(); ++i)
    std::cout << fmt::format("{:5d} {:16.3f} {:17}\n", i + 1, body.frequencies_hz[i],
                             i < static_cast<int>(full.size()) ? fmt::format("{:.3f}", full[i]) : std::string("-"));
  return kOk;
}

const RegisterCommand registration{
    "reduce",
    "Craig-Bampton reduction of a mesh (.inp, .bdf, .cdb, .unv; optionally with its FE tool's K and M) or wheelset "
    "(.json) into a .rfmodal file",
    [](CLI::App& app) {
      auto o = std::make_shared<ReduceOptions>();
      app.add_option("INPUT", o->input, "Mesh file (.inp, .bdf/.nas, .cdb, .unv) or wheelset file (.json)")->required();
      app.add_option("--format", o->format, "auto|calculix|abaqus|nastran|ansys|unv|wheelset")
          ->check(CLI::IsMember({"auto", "calculix", "abaqus", "nastran", "ansys", "unv", "wheelset"}));
      app.add_option("--units", o->units,
                     fmt::format("unit system the FE files are written in ({}; default m-kg-s), converted to SI; "
                                 "--E and --rho stay in SI",
                                 fmt::join(fe::io::unitSystemNames(), ", ")));
      app.add_option("--interface", o->interface_sets, "interface node sets, each tied to a 6-DOF point")
          ->required()
          ->delimiter(',');
      app.add_option("--modes", o->modes, "number of fixed-interface modes (default 20)")->check(CLI::PositiveNumber);
      app.add_option("--fmax", o->fmax, "all fixed-interface modes up to this frequency [Hz]")
          ->check(CLI::PositiveNumber);
      app.add_option("--damping", o->damping, "modal damping ratio of every mode [-]")->check(CLI::Range(0.0, 1.0));
      app.add_option("--E", o->E, "Young's modulus [Pa] (default: the wheelset file's, else steel)")
          ->check(CLI::PositiveNumber)
          ->each([o](const std::string&) { o->material_given = true; });
      app.add_option("--nu", o->nu, "Poisson's ratio [-]")->check(CLI::Range(0.0, 0.49))->each([o](const std::string&) {
        o->material_given = true;
      });
      app.add_option("--rho", o->rho, "density [kg/m^3]")->check(CLI::PositiveNumber)->each([o](const std::string&) {
        o->material_given = true;
      });
      app.add_option("--element", o->element, "hex8i or hex8")->check(CLI::IsMember({"hex8i", "hex8"}));
      app.add_option("--mass", o->mass, "lumped (default, as the multibody engine uses) or consistent")
          ->check(CLI::IsMember({"consistent", "lumped"}));
      app.add_option("--stiffness-matrix", o->stiffness_matrix,
                     "free-body stiffness of the FE tool: CalculiX .sti, Abaqus .mtx, ANSYS Harwell-Boeing");
      app.add_option("--mass-matrix", o->mass_matrix, "free-body mass of the FE tool: .mas, .mtx, Harwell-Boeing");
      app.add_option("--dof-map", o->dof_map,
                     "equation map: CalculiX .dof, ANSYS .mapping (default: beside the matrix)");
      app.add_option("--out", o->out, "Output file (.rfmodal)")->required();
      app.add_flag("--force", o->force, "reduce even when --out holds a reduction of the same inputs");
      app.add_flag("--compare-full", o->compare_full,
                   "also solve the full model (same interface ties) in the band and report its frequencies");
      app.add_option("--static-correction", o->static_correction,
                     "residual attachment modes for wheel-rail loads on the running surfaces: tread (default for "
                     "wheelset .json files) or none (default for meshes)")
          ->check(CLI::IsMember({"auto", "tread", "none"}));
      app.add_flag("--json", o->json, "print JSON");
      return [o] { return runReduce(*o); };
    }};

}  // namespace
}  // namespace railflex::cli
