#include "scenarios/report/sweep_slurm.hpp"

#include <cstdio>
#include <sstream>

#include <fmt/format.h>

#include "estimator/io/strict_yaml.hpp"

namespace gf {
namespace {

/// #SBATCH lines are not shell: a path there cannot be quoted, and '%' is a filename pattern.
const std::string& sbatchPath(const std::string& p) {
  if (p.find_first_of(" \t\n%'\"\\") != std::string::npos)
    throw InputError("sweep --slurm: path '" + p + "' holds a space, quote, backslash or '%', which #SBATCH lines cannot carry");
  return p;
}

std::string header(const SlurmJob& job, const SlurmOptions& o, const std::string& name, int cpus,
                   const std::string& time, const std::string& log) {
  std::ostringstream s;
  s << "#SBATCH --job-name=" << name << "\n";
  s << "#SBATCH --cpus-per-task=" << cpus << "\n";
  s << "#SBATCH --time=" << time << "\n";
  if (!o.partition.empty()) s << "#SBATCH --partition=" << o.partition << "\n";
  s << "#SBATCH --chdir=" << sbatchPath(job.workdir) << "\n";
  s << "#SBATCH --output=" << sbatchPath(job.out) << "/slurm/" << log << "\n";
  s << "set -euo pipefail\n";
  if (!job.data_dir.empty()) s << "export GF_DATA_DIR=" << shellQuote(job.data_dir) << "\n";
  return s.str();
}

}  // namespace

std::string shellQuote(const std::string& w) {
  if (!w.empty() && w.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=./:,@") ==
                        std::string::npos)
    return w;
  std::string q = "'";
  for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

void validateSlurmTime(const std::string& t) {
  const auto digits = [](const std::string& s, std::size_t lo, std::size_t hi) {
    return s.size() >= lo && s.size() <= hi && s.find_first_not_of("0123456789") == std::string::npos;
  };
  bool ok = digits(t, 1, 9);  // minutes
  if (!ok) {
    // [D-]H[H][:MM[:SS]]: an optional day count, then 1-3 colon-separated fields.
    std::string rest = t;
    const auto dash = rest.find('-');
    if (dash != std::string::npos) {
      ok = digits(rest.substr(0, dash), 1, 9);
      rest = rest.substr(dash + 1);
    } else {
      ok = true;
    }
    std::vector<std::string> fields;
    std::size_t from = 0;
    for (std::size_t colon; (colon = rest.find(':', from)) != std::string::npos; from = colon + 1)
      fields.push_back(rest.substr(from, colon - from));
    fields.push_back(rest.substr(from));
    ok = ok && fields.size() <= 3 && digits(fields[0], 1, 2) && (fields.size() > 1 || dash != std::string::npos);
    for (std::size_t k = 1; ok && k < fields.size(); ++k) ok = digits(fields[k], 2, 2);
  }
  if (!ok) throw InputError("sweep --time '" + t + "': expected HH:MM:SS, MM:SS, D-HH:MM:SS or minutes");
}

std::string arrayScript(const SlurmJob& job, const SlurmOptions& o) {
  const int n = o.array_size;
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# A sweep as a Slurm array job, written by `groundfusion sweep ... --slurm`; edit freely.\n"
    << "# Run list: " << job.runs << " runs (" << job.describe << "), fixed by the arguments below.\n"
    << "# Task K runs shard K of " << n << ": every " << n << "-th run of the list from K, into shard<K>/.\n"
    << "#   submit:            sbatch sweep.sbatch, then sbatch --dependency=afterok:<job id> merge.sbatch\n"
    << "#   rerun task K only: sbatch --array=K sweep.sbatch (the runs it finished are not run again)\n"
    << "#SBATCH --array=0-" << n - 1 << "\n"
    << header(job, o, job.name, o.cpus_per_task, o.time, "shard_%a.log");
  s << "exec " << shellQuote(job.program);
  for (const auto& a : job.sweep) s << " " << shellQuote(a);
  s << " \\\n  --jobs \"${SLURM_CPUS_PER_TASK:-" << o.cpus_per_task << "}\" --shard \"${SLURM_ARRAY_TASK_ID}/" << n
    << "\" \\\n  --out " << shellQuote(job.out) << "/shard\"${SLURM_ARRAY_TASK_ID}\"\n";
  return s.str();
}

std::string mergeScript(const SlurmJob& job, const SlurmOptions& o) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Merges the " << o.array_size << " shards of sweep.sbatch into all/; submit it after the array job:\n"
    << "#   sbatch --dependency=afterok:<array job id> merge.sbatch\n"
    << "# A run that is missing is named and the merge exits 2: rerun its task\n"
    << "# (sbatch --array=K sweep.sbatch), then this again.\n"
    << header(job, o, job.name + "-merge", 1, "00:30:00", "merge.log");
  s << "exec " << shellQuote(job.program) << " sweep merge " << shellQuote(job.out) << "/shard{0.." << o.array_size - 1
    << "} \\\n  --out " << shellQuote(job.out) << "/all\n";
  return s.str();
}

std::string submitSbatch(const std::string& script, const std::vector<std::string>& extra) {
  std::string cmd = "sbatch --parsable";
  for (const auto& e : extra) cmd += " " + shellQuote(e);
  cmd += " " + shellQuote(script) + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw InputError("sweep --submit: cannot start sbatch");
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int status = pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  if (status != 0) throw InputError("sweep --submit: `" + cmd.substr(0, cmd.size() - 5) + "` failed: " + out);
  // --parsable prints "<job id>[;<cluster>]".
  std::string id = out.substr(0, out.find(';'));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw InputError("sweep --submit: sbatch printed '" + out + "', not a job id");
  return id;
}

}  // namespace gf
