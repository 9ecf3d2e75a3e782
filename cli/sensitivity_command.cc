// `touchdown sensitivity STUDY [-o DIR] [--threads N] [--resume]`: OAT derivatives or Morris
// elementary effects.
#include <cstdio>
#include <memory>

#include "common.h"
#include "study_command.h"
#include "touchdown/optimize/sensitivity.h"

namespace touchdown::cli {

void RegisterSensitivity(CLI::App& app) {
  auto o = std::make_shared<StudyCliOptions>();  // owned by the callback, freed with `app`
  CLI::App* cmd = app.add_subcommand(
      "sensitivity", "one-at-a-time derivatives or Morris elementary effects of summary metrics");
  AddStudyOptions(cmd, o.get(), "out/sensitivity");
  cmd->callback([o] {
    RunCommand([o] {
      return RunStudyCommand(
          *o, optimize::StudyKind::kSensitivity, "sensitivity",
          [o](const optimize::StudySpec& study, std::shared_ptr<const optimize::Evaluator> ev,
              const optimize::EngineOptions& eo) {
            const optimize::SensitivitySummary s = optimize::RunSensitivity(study, ev, eo);
            std::fputs(s.BriefReport().c_str(), stdout);
            std::printf("  wrote %s/sensitivity.json, history.csv and evaluations.csv\n",
                        o->output_dir.c_str());
            return 0;
          });
    });
  });
}

}  // namespace touchdown::cli
