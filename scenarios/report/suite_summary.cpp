#include "scenarios/report/suite_summary.hpp"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "estimator/io/atomic_file.hpp"
#include "scenarios/report/report.hpp"

namespace gf {

SuiteEntry loadSuiteEntry(const std::string& file, const std::string& run_dir, int exit_code) {
  SuiteEntry e{file, run_dir, exit_code, true, nullptr};
  std::ifstream in(run_dir + "/results.json");
  if (in) {
    try {
      e.results = nlohmann::json::parse(in);
      e.gating = e.results.value("gating", true);
    } catch (const nlohmann::json::exception&) {
      e.results = nullptr;
    }
  }
  return e;
}

int finishedExitCode(const nlohmann::json& results) {
  if (!results.is_object() || !results.contains("checks") || !results.contains("passed") ||
      !results["passed"].is_boolean())
    return -1;
  if (results.contains("validity") && results["validity"].is_object() && results["validity"].value("valid", true) == false)
    return 2;
  return results["passed"].get<bool>() ? 0 : 1;
}

std::string xmlEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&apos;"; break;
      default: o += c;
    }
  }
  return o;
}

namespace {

std::string junit(const std::vector<SuiteEntry>& entries) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"groundfusion\">\n";
  for (const auto& e : entries) {
    const std::string name = e.results.is_object() ? e.results.value("scenario", e.file) : e.file;
    const auto checks = e.results.is_object() ? e.results["checks"] : nlohmann::json::array();
    int failures = 0;
    for (const auto& c : checks) failures += checkStatus(c) == "passed" ? 0 : 1;
    const bool invalid = e.results.is_object() && e.results.contains("validity") &&
                         e.results["validity"]["valid"] == false;
    if (!e.results.is_object() || invalid) failures += 1;
    o << fmt::format("  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\">\n", xmlEscape(name),
                     std::max<std::size_t>(1, checks.size() + (invalid ? 1 : 0)), failures);
    if (invalid) {
      std::string why;
      for (const auto& p : e.results["validity"]["problems"]) why += (why.empty() ? "" : "; ") + p.get<std::string>();
      o << fmt::format("    <testcase name=\"validity\" classname=\"{}\"><failure message=\"invalid run: {}\"/></testcase>\n",
                       xmlEscape(name), xmlEscape(why));
    }
    if (!e.results.is_object())
      o << fmt::format("    <testcase name=\"run\" classname=\"{}\"><error message=\"run exited {} without results.json\"/></testcase>\n",
                       xmlEscape(name), e.exit_code);
    for (const auto& c : checks) {
      o << fmt::format("    <testcase name=\"{}\" classname=\"{}\">", xmlEscape(c["name"].get<std::string>()), xmlEscape(name));
      if (checkStatus(c) != "passed")  // suite runs --require-all: not measured is a failure there
        o << fmt::format("<failure message=\"{}\"/>", xmlEscape(c["detail"].get<std::string>()));
      if (!e.gating) o << "<system-out>non-gating</system-out>";
      o << "</testcase>\n";
    }
    o << "  </testsuite>\n";
  }
  o << "</testsuites>\n";
  return o.str();
}

std::string markdown(const std::vector<SuiteEntry>& entries, double wall_s, int jobs) {
  std::ostringstream o;
  o << fmt::format("# Suite summary\n\n{} scenarios, {:.1f} s wall time, {} parallel jobs.\n\n",
                   entries.size(), wall_s, jobs);
  o << "| scenario | gating | verdict | ATE RMSE [m] | init | failed checks |\n|---|---|---|---|---|---|\n";
  for (const auto& e : entries) {
    if (!e.results.is_object()) {
      o << "| " << e.file << " | ? | **ERROR** (exit " << e.exit_code << ") | — | — | see log |\n";
      continue;
    }
    const auto& r = e.results;
    std::string failed;
    for (const auto& c : r["checks"])
      if (checkStatus(c) != "passed")
        failed += (failed.empty() ? "" : ", ") + c["name"].get<std::string>() +
                  (checkStatus(c) == "not_measured" ? " (not measured)" : "");
    const auto& ate = r["metrics"]["ate_rmse_m"];
    const auto& mode = r["metrics"]["init_mode"];
    o << "| " << r.value("scenario", "") << " | " << (e.gating ? "yes" : "no") << " | "
      << (r.contains("validity") && r["validity"]["valid"] == false ? "**INVALID**"
          : r["passed"].get<bool>()                                  ? "pass"
                                                                     : "**FAIL**")
      << " | "
      << (ate.is_number() ? fmt::format("{:.3f}", ate.get<double>()) : "—") << " | "
      << (mode.is_string() ? mode.get<std::string>() : "—") << " | " << failed << " |\n";
  }
  return o.str();
}

}  // namespace

void writeSuiteSummary(const std::string& out_dir, const std::vector<SuiteEntry>& entries,
                       double wall_s, int jobs) {
  nlohmann::json j = {{"wall_s", wall_s}, {"jobs", jobs}, {"runs", nlohmann::json::array()}};
  for (const auto& e : entries)
    j["runs"].push_back({{"file", e.file}, {"run_dir", e.run_dir}, {"exit_code", e.exit_code}, {"results", e.results}});
  writeFileAtomically(out_dir + "/summary.json", [&](std::ostream& o) { o << j.dump(2) << "\n"; });
  writeFileAtomically(out_dir + "/junit.xml", [&](std::ostream& o) { o << junit(entries); });
  writeFileAtomically(out_dir + "/summary.md", [&](std::ostream& o) { o << markdown(entries, wall_s, jobs); });
}

}  // namespace gf
