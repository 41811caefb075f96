#include "sim/app/studies/tune_study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <nlopt.hpp>
#include <sstream>
#include <variant>

#include "render/reports/html/report.hpp"
#include "render/reports/plot/figure_writer.hpp"
#include "sim/app/files/output_folder.hpp"
#include "sim/app/studies/tune_spec.hpp"
#include "sim/core/input_error.hpp"
#include "sim/scenario/load.hpp"
#include "sim/scenario/schema.hpp"

namespace rowsim::app {
namespace {

namespace fs = std::filesystem;

// The objective NLopt sees for a candidate with a failed run: worse than
// any real one, and finite (NLopt's methods need numbers).
constexpr double kFailedObjective = 1e30;
// NLopt stops a continuous search when a step changes the objective by
// less than this (in the objective's own unit: 0.01 mm for an RMS in mm,
// below the seed spread of any tracking figure) ...
constexpr double kObjectiveTolerance = 0.01;
// ... or moves the keys by less than this fraction of their values.
constexpr double kParameterTolerance = 1e-3;
// A local method's first step, as a fraction of each key's range.
constexpr double kFirstStepFraction = 0.25;

struct Candidate {
  std::size_t index = 0;
  std::string phase;                // "base", "search" or "holdout"
  std::string label;                // what it is: "base", "search", "best", "base"
  std::vector<std::string> values;  // each parameter's value as the runs were given it
  int first_seed = 1;
  int last_seed = 1;
  double objective = std::numeric_limits<double>::quiet_NaN();
  double penalized = std::numeric_limits<double>::quiet_NaN();
  bool feasible = false;
  int failed_runs = 0;
  // Mean over the seeds, by scenario (its file's stem) and metric.
  std::map<std::string, std::map<std::string, double>> means;
};

std::string realText(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

std::string valueText(const TuneParameter& p, double v) {
  return p.integer ? std::to_string(std::lround(v)) : realText(v);
}

nlopt::algorithm algorithmOf(const std::string& method) {
  if (method == "bobyqa") return nlopt::LN_BOBYQA;
  if (method == "neldermead") return nlopt::LN_NELDERMEAD;
  if (method == "cobyla") return nlopt::LN_COBYLA;
  if (method == "direct") return nlopt::GN_DIRECT_L;
  return nlopt::LN_SBPLX;
}

// The metrics the tune reads: the objective's and the constraints'.
std::vector<std::string> usedMetrics(const TuneSpec& spec) {
  std::vector<std::string> out;
  for (const TuneTerm& t : spec.objective) out.push_back(t.metric);
  for (const TuneConstraint& c : spec.constraints) {
    if (std::find(out.begin(), out.end(), c.metric) == out.end()) out.push_back(c.metric);
  }
  return out;
}

class Tuner {
 public:
  Tuner(const TuneSpec& spec, const TuneRun& request, const fs::path& dir)
      : spec_(spec), request_(request), dir_(dir), metrics_(usedMetrics(spec)) {}

  // Runs the candidate with `values` on seeds first..last of every scenario.
  // A search candidate already run is not run again.
  const Candidate& evaluate(const std::vector<std::string>& values, const std::string& phase,
                            const std::string& label, int first_seed, int last_seed,
                            bool keep_runs) {
    std::string key = phase == "holdout" ? "" : "seeds " + std::to_string(first_seed);
    for (const std::string& v : values) key += "|" + v;
    if (phase != "holdout") {
      const auto seen = evaluated_.find(key);
      if (seen != evaluated_.end()) return candidates_[seen->second];
    }
    Candidate c;
    c.index = candidates_.size();
    c.phase = phase;
    c.label = label;
    c.values = values;
    c.first_seed = first_seed;
    c.last_seed = last_seed;
    char folder_name[16];
    std::snprintf(folder_name, sizeof folder_name, "%04zu", c.index);
    const fs::path folder = dir_ / "runs" / folder_name;
    std::vector<Case> cases;
    for (const fs::path& scenario_file : spec_.scenarios) {
      for (int seed = first_seed; seed <= last_seed; ++seed) {
        Case run{scenario_file.stem().string() + " seed " + std::to_string(seed),
                 scenario_file,
                 {},
                 folder / scenario_file.stem() / std::to_string(seed)};
        for (const auto& [k, v] : spec_.sets) run.sets.push_back(k + "=" + v);
        for (std::size_t i = 0; i < values.size(); ++i) {
          run.sets.push_back(spec_.parameters[i].key + "=" + values[i]);
        }
        run.sets.push_back("sim.seed=" + std::to_string(seed));
        // A run removed once scored needs to write only what is scored.
        run.summary_only = !keep_runs;
        cases.push_back(run);
      }
    }
    const std::vector<CaseResult> results =
        runCasesOn(request_.engine, cases, folder, "rowsim-tune", true);
    runs_used_ += cases.size();
    score(c, cases, results);
    if (!keep_runs) fs::remove_all(folder);
    if (!request_.quiet) {
      std::cerr << "tune: candidate " << c.index << " (" << label;
      for (std::size_t i = 0; i < values.size(); ++i) {
        std::cerr << (i == 0 ? ": " : ", ") << spec_.parameters[i].key << "=" << values[i];
      }
      std::cerr << ") objective " << (c.failed_runs > 0 ? "failed" : realText(c.penalized))
                << (c.feasible || c.failed_runs > 0 ? "" : " (infeasible)") << "; runs "
                << runs_used_;
      if (phase != "holdout") std::cerr << "/" << spec_.budget_runs;
      std::cerr << "\n";
    }
    evaluated_[key] = c.index;
    candidates_.push_back(c);
    return candidates_.back();
  }

  std::size_t runsUsed() const { return runs_used_; }
  const std::vector<Candidate>& candidates() const { return candidates_; }
  const std::vector<std::string>& metrics() const { return metrics_; }

 private:
  void score(Candidate& c, const std::vector<Case>& cases,
             const std::vector<CaseResult>& results) const {
    std::map<std::string, std::map<std::string, std::vector<double>>> values;
    for (std::size_t i = 0; i < results.size(); ++i) {
      const CaseResult& r = results[i];
      const bool ran = (r.exit_code == 0 || r.exit_code == 1) && r.summary.is_object();
      if (!ran) {
        ++c.failed_runs;
        if (!request_.quiet) std::cerr << "tune: run " << cases[i].label << " failed:\n" << r.log;
        continue;
      }
      const std::string stem = cases[i].scenario.stem().string();
      for (const std::string& m : metrics_) {
        const nlohmann::json& v = r.summary["metrics"][m];
        if (v.is_number()) {
          values[stem][m].push_back(v.get<double>());
        } else {
          ++c.failed_runs;  // a run without the metric cannot be scored
        }
      }
    }
    if (c.failed_runs > 0) {
      c.penalized = kFailedObjective;
      return;
    }
    double objective = 0.0;
    double violation = 0.0;
    for (const auto& [stem, by_metric] : values) {
      for (const auto& [m, v] : by_metric) {
        double sum = 0.0;
        for (const double x : v) sum += x;
        c.means[stem][m] = sum / static_cast<double>(v.size());
      }
    }
    for (const TuneTerm& t : spec_.objective) {
      double sum = 0.0;
      for (const auto& [stem, means] : c.means) sum += means.at(t.metric);
      objective += t.weight * sum / static_cast<double>(c.means.size());
    }
    // Each scenario's seed mean within each bound; a violation counts
    // relative to the bound (or absolutely for a bound of 0).
    for (const TuneConstraint& k : spec_.constraints) {
      for (const auto& [stem, means] : c.means) {
        const double m = means.at(k.metric);
        if (k.max && m > *k.max) violation += (m - *k.max) / std::max(std::abs(*k.max), 1e-12);
        if (k.min && m < *k.min) violation += (*k.min - m) / std::max(std::abs(*k.min), 1e-12);
      }
    }
    c.objective = objective;
    c.feasible = violation == 0.0;
    c.penalized = objective + spec_.penalty * violation;
  }

  const TuneSpec& spec_;
  const TuneRun& request_;
  fs::path dir_;
  std::vector<std::string> metrics_;
  std::vector<Candidate> candidates_;
  std::map<std::string, std::size_t> evaluated_;
  std::size_t runs_used_ = 0;
};

// The base scenario's own value of each parameter (the first scenario's,
// with the tune's overrides).
std::vector<double> baseValues(const TuneSpec& spec) {
  scenario::Scenario s = scenario::loadScenario(spec.scenarios.front());
  for (const auto& [k, v] : spec.sets)
    scenario::applyOverride(s, k + "=" + v, spec.source.string());
  std::vector<double> out;
  for (const TuneParameter& p : spec.parameters) {
    const scenario::ValueRef ref = scenario::findKey(p.key)->ref(s);
    out.push_back(std::holds_alternative<int*>(ref) ? *std::get<int*>(ref)
                                                    : *std::get<double*>(ref));
  }
  return out;
}

// One continuous search of the real parameters with the integers fixed.
struct Search {
  Tuner* tuner = nullptr;
  const TuneSpec* spec = nullptr;
  std::vector<std::string> fixed;  // every parameter's text; the real ones replaced per point
  std::vector<std::size_t> reals;  // indices of the real parameters
  nlopt::opt* opt = nullptr;
  std::exception_ptr error;  // an exception from a run, rethrown after NLopt returns
};

double searchObjective(const std::vector<double>& x, std::vector<double>& /*gradient*/,
                       void* data) {
  Search& search = *static_cast<Search*>(data);
  if (search.error) return kFailedObjective;
  if (search.tuner->runsUsed() + search.spec->runsPerCandidate() > search.spec->budget_runs) {
    search.opt->force_stop();
    return kFailedObjective;
  }
  std::vector<std::string> values = search.fixed;
  for (std::size_t j = 0; j < search.reals.size(); ++j) {
    values[search.reals[j]] = valueText(search.spec->parameters[search.reals[j]], x[j]);
  }
  try {
    return search.tuner->evaluate(values, "search", "search", 1, search.spec->seeds, false)
        .penalized;
  } catch (...) {
    search.error = std::current_exception();
    search.opt->force_stop();
    return kFailedObjective;
  }
}

// Every combination of the integer parameters' values, the base's first.
std::vector<std::vector<long>> integerGrid(const TuneSpec& spec, const std::vector<double>& base) {
  std::vector<std::vector<long>> grid{{}};
  std::vector<long> base_combo;
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    const TuneParameter& p = spec.parameters[i];
    if (!p.integer) continue;
    base_combo.push_back(std::clamp(std::lround(base[i]), std::lround(p.min), std::lround(p.max)));
    std::vector<std::vector<long>> next;
    for (const auto& combo : grid) {
      for (long v = std::lround(p.min); v <= std::lround(p.max); ++v) {
        auto c = combo;
        c.push_back(v);
        next.push_back(c);
      }
    }
    grid = next;
  }
  std::stable_partition(grid.begin(), grid.end(),
                        [&](const std::vector<long>& c) { return c == base_combo; });
  return grid;
}

void runSearch(Tuner& tuner, const TuneSpec& spec, const std::vector<double>& base) {
  std::vector<std::size_t> reals;
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    if (!spec.parameters[i].integer) reals.push_back(i);
  }
  const std::vector<std::vector<long>> grid = integerGrid(spec, base);
  const std::size_t cost = spec.runsPerCandidate();
  for (std::size_t g = 0; g < grid.size(); ++g) {
    std::vector<std::string> fixed(spec.parameters.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
      fixed[i] = spec.parameters[i].integer ? std::to_string(grid[g][k++]) : "";
    }
    // This combination's share of what is left, so that a search that ends
    // early leaves its runs to the next.
    const std::size_t left_candidates = (spec.budget_runs - tuner.runsUsed()) / cost;
    const std::size_t share = std::max<std::size_t>(1, left_candidates / (grid.size() - g));
    if (reals.empty()) {
      tuner.evaluate(fixed, "search", "search", 1, spec.seeds, false);
      continue;
    }
    nlopt::opt opt(algorithmOf(spec.method), static_cast<unsigned>(reals.size()));
    std::vector<double> lower, upper, x, step;
    for (const std::size_t i : reals) {
      const TuneParameter& p = spec.parameters[i];
      lower.push_back(p.min);
      upper.push_back(p.max);
      x.push_back(std::clamp(base[i], p.min, p.max));
      step.push_back(kFirstStepFraction * (p.max - p.min));
    }
    opt.set_lower_bounds(lower);
    opt.set_upper_bounds(upper);
    if (spec.method != "direct") opt.set_initial_step(step);
    opt.set_maxeval(static_cast<int>(share));
    opt.set_ftol_abs(kObjectiveTolerance);
    opt.set_xtol_rel(kParameterTolerance);
    Search search{&tuner, &spec, fixed, reals, &opt, nullptr};
    opt.set_min_objective(searchObjective, &search);
    double best = 0.0;
    try {
      opt.optimize(x, best);
    } catch (const nlopt::forced_stop&) {
      // The budget ran out, or a run threw (rethrown below).
    } catch (const nlopt::roundoff_limited&) {
      // As good as the method can tell apart: this combination is done.
    }
    if (search.error) std::rethrow_exception(search.error);
    if (tuner.runsUsed() + cost > spec.budget_runs) break;
  }
}

// The lowest penalized objective among the candidates run on the search
// seeds without a failed run (the base included).
const Candidate* bestOf(const std::vector<Candidate>& candidates) {
  const Candidate* best = nullptr;
  for (const Candidate& c : candidates) {
    if (c.phase == "holdout" || c.failed_runs > 0) continue;
    if (best == nullptr || c.penalized < best->penalized) best = &c;
  }
  return best;
}

std::string seedRange(const Candidate& c) {
  return c.first_seed == c.last_seed
             ? std::to_string(c.first_seed)
             : std::to_string(c.first_seed) + "-" + std::to_string(c.last_seed);
}

void writeTuneCsv(const TuneSpec& spec, const Tuner& tuner, const fs::path& file) {
  std::ofstream out(file);
  out << "candidate,phase,label,seeds";
  for (const TuneParameter& p : spec.parameters) out << "," << p.key;
  out << ",objective,penalized_objective,feasible,failed_runs";
  for (const fs::path& s : spec.scenarios) {
    for (const std::string& m : tuner.metrics()) out << "," << s.stem().string() << ":" << m;
  }
  out << "\n";
  for (const Candidate& c : tuner.candidates()) {
    out << c.index << "," << c.phase << "," << c.label << "," << seedRange(c);
    for (const std::string& v : c.values) out << "," << v;
    const auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v).dump() : ""; };
    out << "," << number(c.objective) << "," << (c.failed_runs > 0 ? "" : number(c.penalized))
        << "," << (c.feasible ? "true" : "false") << "," << c.failed_runs;
    for (const fs::path& s : spec.scenarios) {
      for (const std::string& m : tuner.metrics()) {
        out << ",";
        const auto it = c.means.find(s.stem().string());
        if (it != c.means.end() && it->second.count(m))
          out << nlohmann::json(it->second.at(m)).dump();
      }
    }
    out << "\n";
  }
  if (!out) throw std::runtime_error(file.string() + ": write failed");
}

std::string objectiveText(const TuneSpec& spec) {
  std::string text;
  for (const TuneTerm& t : spec.objective) {
    text += (text.empty() ? "" : " + ") + realText(t.weight) + " x " + t.metric;
  }
  return text + " (mean over scenarios and seeds)";
}

void writeBestYaml(const TuneSpec& spec, const Candidate& best, const Candidate& best_held,
                   const Candidate& base, const Candidate& base_held, const fs::path& file) {
  std::ofstream out(file);
  out << "# rowsim tune " << spec.name << " (" << spec.source.string() << "): the best candidate\n"
      << "# objective " << objectiveText(spec) << "\n"
      << "#   search seeds " << seedRange(best) << ": " << realText(best.objective) << " (base "
      << realText(base.objective) << ")\n"
      << "#   held-out seeds " << seedRange(best_held) << ": " << realText(best_held.objective)
      << " (base " << realText(base_held.objective) << ")\n"
      << "# Use it as overrides: rowsim run SCENARIO";
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    out << " --set " << spec.parameters[i].key << "=" << best.values[i];
  }
  out << "\n# or as a sweep file's `set:` mapping.\n";
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    out << spec.parameters[i].key << ": " << best.values[i] << "\n";
  }
  if (!out) throw std::runtime_error(file.string() + ": write failed");
}

void writeConvergencePlot(const TuneSpec& spec, const Tuner& tuner, const Candidate& base,
                          const fs::path& stem) {
  plot::Curve each;
  each.label = "each candidate";
  each.style = plot::Curve::Style::Points;
  each.marker = plot::Curve::Marker::OpenCircle;
  plot::Curve best_so_far;
  best_so_far.label = "best so far";
  best_so_far.style = plot::Curve::Style::Steps;
  double best = std::numeric_limits<double>::infinity();
  for (const Candidate& c : tuner.candidates()) {
    if (c.phase == "holdout") continue;
    const double y = c.failed_runs > 0 ? std::numeric_limits<double>::quiet_NaN() : c.penalized;
    each.x.push_back(static_cast<double>(c.index));
    each.y.push_back(y);
    if (std::isfinite(y)) best = std::min(best, y);
    best_so_far.x.push_back(static_cast<double>(c.index));
    best_so_far.y.push_back(std::isfinite(best) ? best : std::numeric_limits<double>::quiet_NaN());
  }
  plot::Panel panel;
  panel.title = objectiveText(spec) + ", seeds 1-" + std::to_string(spec.seeds);
  panel.x_label = "candidate";
  panel.y_label = "objective (with penalties)";
  panel.curves = {each, best_so_far};
  panel.horizontal_lines.push_back({base.penalized, "base scenario's values"});
  plot::Figure figure;
  figure.title = "rowsim tune " + spec.name + ": convergence";
  figure.panels = {panel};
  plot::writeFigure(figure, stem);
}

report::ReportSection candidateSection(const TuneSpec& spec, const Tuner& tuner,
                                       const std::string& heading,
                                       const std::vector<const Candidate*>& columns) {
  report::ReportSection section;
  section.heading = heading;
  for (const Candidate* c : columns) {
    std::string values;
    for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
      values += (i == 0 ? "" : ", ") + spec.parameters[i].key + " = " + c->values[i];
    }
    section.facts.emplace_back(c->label + " (seeds " + seedRange(*c) + ")", values);
    section.metrics.push_back({c->label + ": objective", realText(c->objective), "",
                               c->feasible ? "" : "violates a constraint", ""});
    for (const fs::path& s : spec.scenarios) {
      const auto it = c->means.find(s.stem().string());
      if (it == c->means.end()) continue;
      for (const std::string& m : tuner.metrics()) {
        section.metrics.push_back({c->label + ": " + s.stem().string() + " " + m,
                                   realText(it->second.at(m)), "", "", ""});
      }
    }
  }
  return section;
}

}  // namespace

int runTune(const TuneRun& request) {
  const auto started = std::chrono::steady_clock::now();
  const TuneSpec spec = loadTune(request.file);
  const fs::path out =
      request.out_dir.empty() ? fs::path("out") / spec.name : fs::path(request.out_dir);
  OutputFolder folder(out, "tune");
  Tuner tuner(spec, request, folder.staging());
  const std::vector<double> base_values = baseValues(spec);
  std::vector<std::string> base_text;
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    base_text.push_back(valueText(spec.parameters[i], base_values[i]));
  }
  if (!request.quiet) {
    std::cerr << "tune " << spec.name << ": " << spec.parameters.size() << " keys over "
              << spec.scenarios.size() << " scenarios x " << spec.seeds << " seeds ("
              << spec.runsPerCandidate() << " runs a candidate), budget " << spec.budget_runs
              << " runs, NLopt " << spec.method << "\n";
  }
  const std::size_t base_index =
      tuner.evaluate(base_text, "base", "base", 1, spec.seeds, false).index;
  if (tuner.candidates()[base_index].failed_runs > 0) {
    throw InputError(spec.source, "the base scenarios' own values fail to run; see above");
  }
  runSearch(tuner, spec, base_values);
  const std::size_t search_runs = tuner.runsUsed();
  Candidate best = *bestOf(tuner.candidates());
  best.label = "best";
  const Candidate base = tuner.candidates()[base_index];
  const int first_fresh = spec.seeds + 1;
  const int last_fresh = spec.seeds + spec.holdout_seeds;
  const Candidate best_held =
      tuner.evaluate(best.values, "holdout", "best", first_fresh, last_fresh, true);
  const Candidate base_held =
      tuner.evaluate(base.values, "holdout", "base", first_fresh, last_fresh, true);
  if (best_held.failed_runs > 0 || base_held.failed_runs > 0) {
    throw std::runtime_error("runs on the held-out seeds failed (see above): no result to report");
  }

  writeTuneCsv(spec, tuner, folder.staging() / "tune.csv");
  writeBestYaml(spec, best, best_held, base, base_held, folder.staging() / "best.yaml");
  writeConvergencePlot(spec, tuner, base, folder.staging() / "convergence");
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  report::ReportPage page;
  page.title = "rowsim tune: " + spec.name;
  page.subtitle = std::to_string(tuner.candidates().size()) + " candidates, " +
                  std::to_string(tuner.runsUsed()) + " runs";
  report::ReportSection overview;
  overview.heading = "Search";
  overview.facts = {
      {"tune file", spec.source.string()},
      {"objective", objectiveText(spec)},
      {"method", "NLopt " + spec.method +
                     (std::any_of(spec.parameters.begin(), spec.parameters.end(),
                                  [](const TuneParameter& p) { return p.integer; })
                          ? ", within each combination of the integer keys"
                          : "")},
      {"seeds", "search 1-" + std::to_string(spec.seeds) + ", held out " +
                    std::to_string(first_fresh) + "-" + std::to_string(last_fresh)},
      {"runs", std::to_string(search_runs) + " of a budget of " + std::to_string(spec.budget_runs) +
                   " for the search, then " + std::to_string(tuner.runsUsed() - search_runs) +
                   " on the held-out seeds"},
      {"wall time", realText(wall_s) + " s"}};
  for (const fs::path& s : spec.scenarios) overview.facts.emplace_back("scenario", s.string());
  for (const TuneParameter& p : spec.parameters) {
    overview.facts.emplace_back(p.key, std::string(p.integer ? "integer" : "real") + " " +
                                           realText(p.min) + " to " + realText(p.max));
  }
  for (const TuneConstraint& c : spec.constraints) {
    overview.facts.emplace_back("constraint", c.metric + (c.min ? " >= " + realText(*c.min) : "") +
                                                  (c.max ? " <= " + realText(*c.max) : "") +
                                                  " (each scenario's mean)");
  }
  overview.images.push_back(folder.staging() / "convergence.png");
  page.sections.push_back(overview);
  page.sections.push_back(candidateSection(spec, tuner, "On the search seeds", {&best, &base}));
  page.sections.push_back(
      candidateSection(spec, tuner, "On fresh seeds (held out)", {&best_held, &base_held}));
  report::writeReport(page, folder.staging() / "report.html");
  folder.commit();

  if (!request.quiet) {
    std::cout << "best:";
    for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
      std::cout << " " << spec.parameters[i].key << "=" << best.values[i];
    }
    std::cout << "\nobjective on the search seeds " << seedRange(best) << ": "
              << realText(best.objective) << " (base " << realText(base.objective) << ")\n"
              << "objective on the held-out seeds " << seedRange(best_held) << ": "
              << realText(best_held.objective) << " (base " << realText(base_held.objective)
              << ")\n"
              << tuner.runsUsed() << " runs in " << realText(wall_s) << " s; wrote "
              << folder.target().string() << "/tune.csv, best.yaml and report.html\n";
  }
  return 0;
}

}  // namespace rowsim::app
