// groundfusion compare A_DIR B_DIR: two suite or sweep outputs over the same scenarios and seeds
// (e.g. main against a branch, or two configurations) compared figure by figure with paired
// tests over seeds; compare.md and compare.json; exit 1 when a gating figure got significantly
// worse, 2 on bad input.
#include <filesystem>
#include <iostream>

#include "estimator/io/atomic_file.hpp"
#include "scenarios/report/ab_compare.hpp"
#include "tools/cli/commands.hpp"

namespace gf::cli {
namespace fs = std::filesystem;
namespace {

struct CompareArgs {
  std::string a, b;
  std::string out = "runs/compare";
  CompareOptions opts;
};

int runCompare(const CompareArgs& args) {
  const auto a = readCompareRuns(args.a);
  const auto b = readCompareRuns(args.b);
  const CompareResult r = compareRuns(a, b, args.opts);
  const std::string md = compareMarkdown(r, args.opts, args.a, args.b);
  fs::create_directories(args.out);
  writeFileAtomically(args.out + "/compare.md", [&](std::ostream& f) { f << md; });
  writeFileAtomically(args.out + "/compare.json",
                      [&](std::ostream& f) { f << compareJson(r, args.opts, args.a, args.b).dump(2) << "\n"; });
  std::cout << md << "\ncompare: " << args.out << "/compare.md; exit " << (r.any_gating_worse ? 1 : 0) << "\n";
  return r.any_gating_worse ? 1 : 0;
}

void setupCompare(CLI::App& app, int& rc) {
  auto a = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "A/B: two suite or sweep outputs over the same seeds, paired tests per scenario and figure");
  cmd->add_option("a_dir", a->a, "Output of A (summary.json or sweep.json)")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("b_dir", a->b, "Output of B")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--out", a->out, "Folder for compare.md and compare.json");
  cmd->add_option("--alpha", a->opts.alpha, "Significance level (family-wise over the gating figures)")
      ->check(CLI::Range(1e-6, 0.5));
  cmd->add_option("--min-effect", a->opts.min_effect,
                  "Ignore changes below this share of |mean A| (e.g. 0.02 = 2 %)")
      ->check(CLI::Range(0.0, 10.0));
  cmd->callback([a, &rc] { rc = runCompare(*a); });
}

}  // namespace
}  // namespace gf::cli

GF_REGISTER_COMMAND(compare, gf::cli::setupCompare);
