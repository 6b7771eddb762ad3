// groundfusion sweep: a scenario over a parameter grid and N seeds (fault-injection studies,
// Monte-Carlo), in parallel processes; sweep.csv, sweep.json, sweep.md, curves.
//   sweep S.yaml --set faults[0].speed=0.05:0.05:0.25 --seeds 5 --jobs 2 --out DIR
//   sweep S.yaml ... --shard 0/2 --out DIR0   (one slice, for batch schedulers; resumable)
//   sweep S.yaml ... --slurm [--submit]       (sbatch scripts: an array of shards + a merge)
//   sweep merge DIR0 DIR1 --out DIR           (the same summary as one unsharded sweep)
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "estimator/io/atomic_file.hpp"
#include "estimator/io/strict_yaml.hpp"
#include "scenarios/core/scenario.hpp"
#include "scenarios/report/suite_summary.hpp"
#include "scenarios/report/sweep_plan.hpp"
#include "scenarios/report/sweep_slurm.hpp"
#include "scenarios/report/sweep_summary.hpp"
#include "tools/cli/child_runs.hpp"
#include "tools/cli/commands.hpp"

namespace gf::cli {
namespace fs = std::filesystem;
namespace {

struct SweepArgs {
  std::string scenario;
  std::vector<std::string> params;
  int seeds = 1;
  int first_seed = -1;  // < 0: the scenario's seed
  int jobs = 1;
  std::string out = "runs/sweep";
  std::string shard = "0/1";
  bool quick = false;
  bool slurm = false, submit = false;
  SlurmOptions slurm_opts;
  std::vector<std::string> merge_dirs;
  bool allow_missing = false;
};

std::string runLabel(const PlannedRun& r) {
  std::string s = r.name + " (seed " + std::to_string(r.seed);
  for (const auto& [k, v] : r.params) s += ", " + k + "=" + v;
  return s + ")";
}

/// Loads every combination once, so a bad key or value is an error before anything runs.
SweepPlan validatedPlan(const SweepArgs& a, int shard, int shards) {
  if (a.scenario.empty()) throw InputError("sweep: a scenario file is required (or `sweep merge DIRS`)");
  if (!fs::is_regular_file(a.scenario)) throw InputError("sweep: " + a.scenario + ": no such file");
  const Scenario base = loadScenario(a.scenario, a.quick);
  for (const auto& combo : expandGrid(a.params)) {
    std::vector<std::string> sets;
    sets.reserve(combo.size());
    for (const auto& [k, v] : combo) sets.push_back(k + "=" + v);
    loadScenario(a.scenario, a.quick, sets);
  }
  const int first = a.first_seed >= 0 ? a.first_seed : static_cast<int>(base.sim.seed);
  return makeSweepPlan(a.scenario, a.quick, a.params, first, a.seeds, shard, shards);
}

ChildRun childFor(const SweepArgs& a, const PlannedRun& r) {
  const std::string dir = a.out + "/" + r.name;
  ChildRun c{{"run", a.scenario, "--quiet", "--out", dir, "--seed", std::to_string(r.seed)}, dir + ".log"};
  if (a.quick) c.args.push_back("--quick");
  for (const auto& [key, v] : r.params) { c.args.push_back("--set"); c.args.push_back(key + "=" + v); }
  return c;
}

int runSweep(const SweepArgs& a) {
  const auto [shard_i, shard_n] = parseShard(a.shard);
  const SweepPlan plan = validatedPlan(a, shard_i, shard_n);
  if (const auto old = readSweepPlan(a.out); old && (!old->sameStudy(plan) || old->shard != plan.shard))
    throw InputError("sweep: " + a.out + "/sweep_plan.json is another study or shard; resuming needs the same "
                     "scenario, --set, seeds and --shard, or another --out");
  fs::create_directories(a.out);
  writeSweepPlan(a.out, plan);
  std::vector<ChildRun> children;
  std::vector<SweepRun> runs;
  std::vector<std::size_t> to_run;  // index into runs of each child
  for (std::size_t i : plan.mine()) {
    const PlannedRun& pr = plan.runs[i];
    runs.push_back({pr.params, pr.seed, 0, nullptr, pr.combo_index});
    const SuiteEntry done = loadSuiteEntry(a.scenario, a.out + "/" + pr.name, 0);
    const int code = finishedExitCode(done.results);
    if (code >= 0 && done.results.value("seed", -1) == pr.seed) {
      runs.back().exit_code = code;
      runs.back().results = done.results;
      continue;
    }
    children.push_back(childFor(a, pr));
    to_run.push_back(runs.size() - 1);
  }
  if (children.size() < runs.size())
    std::cout << "sweep: " << runs.size() - children.size() << " of " << runs.size()
              << " runs already complete (results.json), not run again\n";
  runChildren(children, a.jobs, [&](std::size_t k, int code) {
    SweepRun& r = runs[to_run[k]];
    r.exit_code = code;
    r.results = loadSuiteEntry(a.scenario, children[k].args[4], code).results;
    std::cout << "  " << (code == 0 ? "pass" : code == 1 ? "FAIL" : "ERROR") << "  " << children[k].args[4] << "\n";
  });
  writeSweepSummary(a.out, runs);
  std::cout << "sweep: " << runs.size() << " of " << plan.runs.size() << " runs (shard " << a.shard << "); summary in "
            << a.out << "/sweep.md\n";
  for (const auto& r : runs)
    if (r.exit_code >= 2) return 2;
  return 0;
}

/// `--slurm`: writes OUT/slurm/sweep.sbatch and merge.sbatch; prints them, or submits both.
int runSlurm(const SweepArgs& a) {
  if (a.shard != "0/1") throw InputError("sweep: --slurm makes the shards itself; drop --shard");
  validateSlurmTime(a.slurm_opts.time);
  const SweepPlan plan = validatedPlan(a, 0, 1);
  SlurmOptions o = a.slurm_opts;
  const int runs = static_cast<int>(plan.runs.size());
  if (o.array_size == 0) o.array_size = std::min(runs, 64);
  if (o.array_size > runs)
    throw InputError(fmt::format("sweep --array-size {}: more tasks than the {} runs of the sweep", o.array_size, runs));
  SlurmJob job;
  job.program = fs::canonical("/proc/self/exe").string();
  job.workdir = fs::current_path().string();
  job.out = fs::absolute(a.out).lexically_normal().string();
  while (job.out.size() > 1 && job.out.back() == '/') job.out.pop_back();
  job.name = "gf-sweep-" + fs::path(a.scenario).stem().string();
  job.sweep = {"sweep", fs::absolute(a.scenario).lexically_normal().string()};
  if (a.quick) job.sweep.push_back("--quick");
  for (const auto& p : a.params) { job.sweep.push_back("--set"); job.sweep.push_back(p); }
  job.sweep.insert(job.sweep.end(), {"--seeds", std::to_string(a.seeds), "--first-seed", std::to_string(plan.first_seed)});
  if (const char* d = std::getenv("GF_DATA_DIR")) job.data_dir = fs::absolute(d).string();
  job.runs = runs;
  job.describe = fmt::format("{} combinations x {} seeds from {}", runs / a.seeds, a.seeds, plan.first_seed);
  const std::string dir = job.out + "/slurm";
  fs::create_directories(dir);
  const std::string array_file = dir + "/sweep.sbatch", merge_file = dir + "/merge.sbatch";
  writeFileAtomically(array_file, [&](std::ostream& f) { f << arrayScript(job, o); });
  writeFileAtomically(merge_file, [&](std::ostream& f) { f << mergeScript(job, o); });
  if (!a.submit) {
    std::cout << "# " << array_file << "\n" << arrayScript(job, o) << "\n# " << merge_file << "\n"
              << mergeScript(job, o) << "\n# dry run: --submit submits both (the merge after the array)\n";
    return 0;
  }
  const std::string array_id = submitSbatch(array_file, {});
  const std::string merge_id = submitSbatch(merge_file, {"--dependency=afterok:" + array_id});
  std::cout << "sweep --slurm: array job " << array_id << " (" << o.array_size << " tasks), merge job " << merge_id
            << " after it; merged summary in " << job.out << "/all/sweep.md\n"
            << "array_job=" << array_id << "\nmerge_job=" << merge_id << "\n";
  return 0;
}

int runMerge(const SweepArgs& a) {
  const MergedSweep m = mergeSweepFolders(a.merge_dirs);
  if (!m.missing.empty()) {
    std::cout << "sweep merge: " << m.missing.size() << " planned runs have no complete results.json:\n";
    for (const auto& r : m.missing) std::cout << "  missing  " << runLabel(r) << "\n";
    if (!a.allow_missing) {
      std::cout << "sweep merge: nothing written; rerun their shards (they skip finished runs), or "
                   "--allow-missing for a summary of the runs there are\n";
      return 2;
    }
  }
  fs::create_directories(a.out);
  writeSweepSummary(a.out, m.runs);
  writeFileAtomically(a.out + "/missing.txt", [&](std::ostream& f) {
    for (const auto& r : m.missing) f << runLabel(r) << "\n";
  });
  std::cout << "sweep merge: " << m.runs.size() << " runs from " << a.merge_dirs.size() << " folders"
            << (m.missing.empty() ? "" : fmt::format(", {} missing (missing.txt)", m.missing.size())) << "; summary in "
            << a.out << "/sweep.md\n";
  return 0;
}

void setupSweep(CLI::App& app, int& rc) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand("sweep", "Run a scenario over a parameter grid and several seeds");
  cmd->add_option("scenario", a->scenario, "Scenario YAML");
  cmd->add_option("--set,--param", a->params,
                  "key.path=v1,v2,... or key.path=start:step:stop (repeatable; cartesian product)");
  cmd->add_option("--seeds", a->seeds, "Seeds per combination (first seed, +1, ...)")->check(CLI::Range(1, 10000));
  cmd->add_option("--first-seed", a->first_seed, "First seed (default: the scenario's seed)")
      ->check(CLI::Range(0, 1 << 30));
  cmd->add_option("--jobs,-j", a->jobs, "Parallel processes")->check(CLI::Range(1, 64));
  cmd->add_option("--out", a->out, "Output folder");
  cmd->add_option("--shard", a->shard,
                  "Run slice i of N of the run list (i/N, 0-based), then `sweep merge`; runs whose results.json "
                  "is complete are not run again");
  cmd->add_flag("--quick", a->quick, "Quick variant");
  cmd->add_flag("--slurm", a->slurm, "Write sbatch scripts (array of shards + merge) to OUT/slurm and print them");
  cmd->add_option("--array-size", a->slurm_opts.array_size, "--slurm: array tasks = shards (default: runs, at most 64)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--partition", a->slurm_opts.partition, "--slurm: partition (default: the cluster's)");
  cmd->add_option("--time", a->slurm_opts.time, "--slurm: time limit per task");
  cmd->add_option("--cpus-per-task", a->slurm_opts.cpus_per_task, "--slurm: CPUs per task (the shard's --jobs)")
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--submit", a->submit, "--slurm: submit both with sbatch and print the job ids");
  CLI::App* merge = cmd->add_subcommand("merge", "Combine the folders of sharded sweeps into one summary");
  merge->add_option("dirs", a->merge_dirs, "Sweep output folders (a shard's folder that is absent: its runs are missing)")
      ->required();
  merge->add_option("--out", a->out, "Output folder")->required();
  merge->add_flag("--allow-missing", a->allow_missing, "Summarise the runs there are when some are missing");
  merge->callback([a, &rc] { rc = runMerge(*a); });
  cmd->callback([a, merge, &rc] {
    if (merge->parsed()) return;
    if (!a->slurm && (a->submit || a->slurm_opts.array_size || !a->slurm_opts.partition.empty()))
      throw InputError("sweep: --submit, --array-size and --partition need --slurm");
    rc = a->slurm ? runSlurm(*a) : runSweep(*a);
  });
}

}  // namespace
}  // namespace gf::cli

GF_REGISTER_COMMAND(sweep, gf::cli::setupSweep);
