// luster-convert --batch: many sets, a progress line each (with ETA), resumable (sets whose outputs
// are newer than their inputs are skipped unless --force), a summary and --report FILE (JSON).
#include "checks.h"
#include "convert.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace luster::convert {

namespace fs = std::filesystem;

namespace {

struct Entry {
  int line = 0;
  std::vector<std::string> paths;
  std::string name;     ///< <n>_<stem>: the set's folder under --out
  InputSet in;          ///< resolved paths (when the line is well-formed)
  std::string problem;  ///< a malformed line
};

/// True when every output of the set exists and none is older than the newest input.
bool upToDate(const std::string& dir, const std::vector<std::string>& names, const InputSet& in) {
  std::error_code ec;
  fs::file_time_type newestInput = fs::file_time_type::min();
  for (const std::string& p : in.files()) {
    const auto t = fs::last_write_time(p, ec);
    if (ec) return false;
    newestInput = std::max(newestInput, t);
  }
  for (const std::string& n : names) {
    const auto t = fs::last_write_time(fs::path(dir) / n, ec);
    if (ec || t < newestInput) return false;
  }
  return true;
}

std::string clock(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%ld:%02ld", s / 60, s % 60);
  return buf;
}

std::string bar(size_t done, size_t total) {
  const size_t width = 20, filled = total ? done * width / total : width;
  return "[" + std::string(filled, '#') + std::string(width - filled, '.') + "]";
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

bool readList(const Options& o, std::vector<Entry>& entries, std::string& error) {
  std::ifstream list(o.batch);
  if (!list || fs::is_directory(o.batch)) {
    error = "cannot open the batch list " + o.batch + (fs::is_directory(o.batch) ? " (it is a directory)." : ".");
    return false;
  }
  const fs::path listDir = fs::path(o.batch).parent_path();
  auto resolve = [&](const std::string& p) { return fs::path(p).is_absolute() ? p : (listDir / p).string(); };
  std::string text;
  for (int lineNo = 1; std::getline(list, text); ++lineNo) {
    const size_t hash = text.find('#');
    if (hash != std::string::npos) text.erase(hash);
    std::istringstream words(text);
    Entry e;
    e.line = lineNo;
    for (std::string w; words >> w;) e.paths.push_back(w);
    if (e.paths.empty()) continue;
    const std::string stem = fs::path(e.paths[0]).stem().string();
    e.name = std::to_string(entries.size() + 1) + "_" + (stem.empty() ? "set" : stem);
    if (e.paths.size() == 1)
      e.in.layers = resolve(e.paths[0]);
    else if (e.paths.size() == 3 || e.paths.size() == 4)
      e.in = {resolve(e.paths[0]), resolve(e.paths[1]), resolve(e.paths[2]),
              e.paths.size() == 4 ? resolve(e.paths[3]) : std::string(), std::string()};
    else
      e.problem = o.batch + " line " + std::to_string(e.line) +
                  ": expected 3 or 4 file names (diffuse specular depth [normals]) or 1 multi-layer EXR, got " +
                  std::to_string(e.paths.size()) + ".";
    entries.push_back(std::move(e));
  }
  if (entries.empty()) {
    error = "the batch list " + o.batch + " holds no input sets.";
    return false;
  }
  return true;
}

}  // namespace

int runBatch(const Options& o, const std::vector<Constraint>& constraints, Runner& runner) {
  std::vector<Entry> entries;
  std::string error;
  if (!readList(o, entries, error)) {
    std::fprintf(stderr, "luster-convert: error: %s\n", error.c_str());
    return 1;
  }
  // Before any set runs: no set's output (nor the report) may replace any set's input or the list,
  // and the output folder must be writable. One collision refuses the whole batch.
  std::vector<NamedPath> allInputs = {{"--batch", o.batch}};
  if (!o.constraintsFile.empty()) allInputs.push_back({"--constraints", o.constraintsFile});
  if (!o.cameraJson.empty()) allInputs.push_back({"--camera-json", o.cameraJson});
  for (const Entry& e : entries)
    for (const NamedPath& p : namedInputs(e.in)) allInputs.push_back({e.name + " " + p.role, p.path});
  std::vector<std::string> allOutputs;
  if (!o.report.empty()) allOutputs.push_back(o.report);
  for (const Entry& e : entries)
    for (const std::string& n : outputFileNames(o, e.name))
      allOutputs.push_back((fs::path(o.out) / e.name / n).string());
  checkOutputsSpareInputs(allInputs, o.out, {}, allOutputs, error);
  if (!error.empty() || !checkOutputFolder(o.out, error)) {
    std::fprintf(stderr, "luster-convert: error: %s\n", error.c_str());
    return 1;
  }

  const size_t total = entries.size();
  size_t converted = 0, skipped = 0, failedCount = 0;
  // The per-set time and the ETA come from the converted sets (failed ones usually stop early).
  double convertMs = 0.0;
  nlohmann::json report = nlohmann::json::array();
  std::vector<std::string> failures, summary;  // summary: one line per set, in order
  for (size_t k = 0; k < total; ++k) {
    const Entry& e = entries[k];
    const std::string dir = (fs::path(o.out) / e.name).string();
    std::printf("[%zu/%zu] %s ... ", k + 1, total, e.name.c_str());
    std::fflush(stdout);
    nlohmann::json item = {{"set", e.name}, {"line", e.line}, {"inputs", e.paths}, {"folder", dir}};
    SetOutcome r;
    std::string status;
    if (!e.problem.empty()) {
      r.error = e.problem;
      status = "failed";
    } else if (!o.force && upToDate(dir, outputFileNames(o, e.name), e.in)) {
      status = "skipped";
    } else {
      r = convertSet(o, constraints, e.in, dir, e.name, runner);
      status = r.ok ? "ok" : "failed";
      if (r.ok) convertMs += r.ms;
    }
    item["status"] = status;
    if (status == "skipped") {
      ++skipped;
      std::printf("skipped (up to date; --force converts it again)");
      summary.push_back("  skipped " + e.name + ": outputs newer than its inputs");
    } else if (status == "ok") {
      ++converted;
      std::printf("ok (%ld ms; largest disparity %s px, holes %s %%)", std::lround(r.ms),
                  fixed(r.largestDisparityPx, 2).c_str(), fixed(r.holePercent, 2).c_str());
      summary.push_back("  ok      " + e.name + ": " + std::to_string(std::lround(r.ms)) + " ms, largest disparity " +
                        fixed(r.largestDisparityPx, 2) + " px, holes " + fixed(r.holePercent, 2) + " %");
      item["ms"] = r.ms;
      item["largest_disparity_px"] = r.largestDisparityPx;
      item["hole_percent"] = r.holePercent;
    } else {
      ++failedCount;
      std::printf("FAILED: %s", r.error.c_str());
      failures.push_back(e.name + ": " + r.error);
      summary.push_back("  failed " + failures.back());
      item["error"] = r.error;
      if (r.ms > 0.0) item["ms"] = r.ms;
    }
    if (!r.warnings.empty()) item["warnings"] = r.warnings;
    for (const std::string& w : r.warnings) std::printf("\n    warning: %s", w.c_str());
    const double perSet = converted ? convertMs / double(converted) : 0.0;
    std::printf("\n        %s %zu/%zu sets done, %.0f ms per set, ETA %s\n", bar(k + 1, total).c_str(), k + 1, total,
                perSet, clock(perSet * double(total - k - 1) / 1000.0).c_str());
    std::fflush(stdout);
    report.push_back(item);
  }
  std::printf("batch: %zu of %zu sets converted, %zu failed, %zu skipped (up to date)\n", converted, total, failedCount,
              skipped);
  for (const std::string& line : summary) std::printf("%s\n", line.c_str());
  int rc = failures.empty() ? 0 : 1;
  if (!o.report.empty()) {
    const nlohmann::json doc = {{"converted", converted}, {"failed", failedCount},         {"skipped", skipped},
                                {"total", total},         {"device", runner.deviceName()}, {"sets", report}};
    if (!engine::writeTextAtomic(o.report, doc.dump(2) + "\n", error)) {
      std::fprintf(stderr, "luster-convert: error: %s\n", error.c_str());
      rc = 1;
    }
  }
  if (!failures.empty()) {
    std::fprintf(stderr, "luster-convert: error: %zu of %zu sets failed:\n", failures.size(), total);
    for (const std::string& f : failures) std::fprintf(stderr, "  %s\n", f.c_str());
  }
  return rc;
}

}  // namespace luster::convert
