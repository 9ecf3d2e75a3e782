// `touchdown optimize STUDY [-o DIR] [--threads N] [--resume]`: NLopt design optimization with
// an out-of-sample validation of the best design.
#include <cstdio>
#include <memory>

#include "common.h"
#include "study_command.h"
#include "touchdown/optimize/optimizer.h"

namespace touchdown::cli {

void RegisterOptimize(CLI::App& app) {
  auto o = std::make_shared<StudyCliOptions>();  // owned by the callback, freed with `app`
  CLI::App* cmd = app.add_subcommand(
      "optimize", "minimise an ensemble aggregate of a summary metric with NLopt");
  AddStudyOptions(cmd, o.get(), "out/optimize");
  cmd->callback([o] {
    RunCommand([o] {
      return RunStudyCommand(
          *o, optimize::StudyKind::kOptimize, "optimize",
          [o](const optimize::StudySpec& study, std::shared_ptr<const optimize::Evaluator> ev,
              const optimize::EngineOptions& eo) {
            const optimize::OptimizeSummary s = optimize::RunOptimize(study, ev, eo);
            std::fputs(s.BriefReport().c_str(), stdout);
            std::printf("  wrote %s/result.json, best.yaml, history.csv and evaluations.csv\n",
                        o->output_dir.c_str());
            return 0;
          });
    });
  });
}

}  // namespace touchdown::cli
