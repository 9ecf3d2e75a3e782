// `touchdown info PROBLEM [--json]`: model summary.
#include <cstdio>
#include <iostream>

#include "common.h"

namespace touchdown::cli {
namespace {

void PrintText(const sim::Model& m) {
  std::printf("problem   %s\n", m.spec.name.c_str());
  std::printf("mesh      %d nodes, %d elements, %d lateral DOFs\n", m.n_nodes, m.n_elements,
              m.n_dof);
  std::printf("reduced   %d flexible modes, %d coordinates\n", m.reduced_modes, m.reduced_dofs);
  std::printf("length    %.6g m\n", m.rotor.length);
  std::printf("mass      %.6g kg\n", m.rotor.mass);
  std::printf("Ip        %.6g kg m^2\n", m.rotor.Ip);
  std::printf("Id (cg)   %.6g kg m^2\n", m.rotor.Id_cg);
  std::printf("cg        %.6g m\n", m.rotor.cg);
  std::printf("components:\n");
  for (const sim::Attachment& a : m.attachments)
    std::printf("  %-12s %-11s at %8.4f m  node %d\n", a.name.c_str(), a.kind.c_str(), a.at,
                a.node);
}

}  // namespace

void RegisterInfo(CLI::App& app) {
  auto opts = std::make_shared<CommonOptions>();  // owned by the callback, freed with `app`
  CLI::App* cmd =
      app.add_subcommand("info", "model summary: nodes, DOFs, length, mass, inertias, components");
  AddCommonOptions(cmd, opts.get(), "problem file (YAML)");
  cmd->add_flag("--json", opts->json, "print JSON");
  cmd->callback([opts] {
    RunCommand([&opts] {
      const auto model = [&] {
        Stage stage("loading " + opts->problem);
        return LoadModel(*opts);
      }();
      PrintWarnings(*model);
      if (opts->json)
        std::cout << InfoJson(*model).dump(2, ' ', false, nlohmann::json::error_handler_t::replace)
                  << "\n";
      else
        PrintText(*model);
      return 0;
    });
  });
}

}  // namespace touchdown::cli
