// `pendular verify [--quick] [--only PREFIX] [--out DIR]`: the wiring; the suite lives in verification/.
#include "commands.hpp"
#include "out_folder.hpp"
#include "pendular/verification.hpp"

namespace pendular::app {

Command add_verify_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("verify", "run the verification suite (report.md, verification.json, plots)");
  auto out = std::make_shared<std::string>("verification");
  auto quick = std::make_shared<bool>(false);
  auto filter = std::make_shared<std::string>();
  cmd->add_option("--out", *out, "output folder");
  cmd->add_flag("--quick", *quick, "every check at reduced resolution (a few minutes)");
  cmd->add_option("--only", *filter, "run only the checks whose id starts with this");
  return [out, quick, filter]() {
    refuse_unusable_out(*out);
    make_out_folder(*out);
    return verification::run_suite(*out, *quick, *filter);
  };
}

}  // namespace pendular::app
