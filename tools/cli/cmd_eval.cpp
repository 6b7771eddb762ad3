// groundfusion eval GT.tum EST.tum: ATE/RPE of an estimated trajectory against ground truth.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "estimator/io/atomic_file.hpp"
#include "estimator/io/strict_yaml.hpp"
#include "estimator/io/tum.hpp"
#include "scenarios/eval/trajectory_eval.hpp"
#include "tools/cli/commands.hpp"

namespace gf::cli {
namespace {

struct EvalArgs {
  std::string gt_path, est_path;
  std::string align = "se3";
  std::string pairing = "first_beyond";
  eval::EvalOptions options;
  bool json = false;
  std::string out_json;
  std::string aligned_out;
  bool strict = false;
};

int runEval(const EvalArgs& a) {
  eval::EvalOptions o = a.options;
  o.align = eval::parseAlignMode(a.align);
  o.rpe_pairing = eval::parseRpePairing(a.pairing);
  const TumOrder order = a.strict ? TumOrder::Strict : TumOrder::Lenient;  // lenient: warnings on stderr
  const auto gt = readTum(a.gt_path, order);
  const auto est = readTum(a.est_path, order);
  eval::EvalResult r;
  try {
    r = eval::evaluate(gt, est, o);
  } catch (const InputError& e) {
    throw InputError(a.est_path + " vs " + a.gt_path + ": " + e.what());
  }
  const nlohmann::json j = r.toJson();
  if (a.json)
    std::cout << j.dump(2) << "\n";
  else
    std::cout << r.table();
  if (!a.out_json.empty())
    writeFileAtomically(a.out_json, [&](std::ostream& os) { os << j.dump(2) << "\n"; });
  if (!a.aligned_out.empty()) writeTum(a.aligned_out, r.est_aligned);
  return 0;
}

void setupEval(CLI::App& app, int& rc) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* cmd = app.add_subcommand(
      "eval", "Evaluate a TUM trajectory against ground truth (ATE, RPE; evo definitions)");
  cmd->add_option("gt", args->gt_path, "ground-truth trajectory (TUM: t tx ty tz qx qy qz qw)")
      ->required();
  cmd->add_option("est", args->est_path, "estimated trajectory (TUM)")->required();
  cmd->add_option("--align", args->align, "alignment: se3 (default), sim3, posyaw, none");
  cmd->add_option("--max-dt", args->options.max_dt,
                  "max timestamp difference for a match, s (default 0.01)");
  cmd->add_option("--rpe-distances", args->options.rpe_distances, "RPE segment lengths, m")
      ->delimiter(',');
  cmd->add_option("--rpe-deltas", args->options.rpe_deltas_s, "RPE time deltas, s")
      ->delimiter(',');
  cmd->add_option("--rpe-pairs", args->pairing,
                  "RPE pairing: first_beyond (KITTI/OpenVINS, default) or nearest (evo all_pairs)");
  cmd->add_flag("--json", args->json, "print JSON instead of the table");
  cmd->add_option("--out", args->out_json, "also write the JSON result to this file");
  cmd->add_option("--save-aligned", args->aligned_out, "write the aligned estimate (TUM)");
  cmd->add_flag("--strict", args->strict,
                "unsorted rows and duplicate stamps are errors (default: sorted, the first of a duplicate "
                "kept, each said on stderr with file:line, as evo matches them)");
  cmd->callback([args, &rc]() {
    try {
      rc = runEval(*args);
    } catch (const InputError& e) {
      std::cerr << "error: " << e.what() << "\n";
      rc = 2;
    }
  });
}

}  // namespace

GF_REGISTER_COMMAND(eval, setupEval);

}  // namespace gf::cli
