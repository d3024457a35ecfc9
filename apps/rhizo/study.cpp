// rhizo study STUDY.yaml [--out DIR]
//
// Runs variants of a base case in one process (issue 5; design §1): each
// variant is the base case with overrides by key path; the variations are
// combined as a cartesian product or zipped. Every variant's run is kept in
// its own output directory; a variant that fails to converge is a result (its
// status shows in the table and on the charts), not a crash. Writes
// study.csv (one row per variant: labels, status, cost, metrics) and charts
// (PNG and SVG, drawn by study_charts.py with matplotlib): accuracy against
// wall time, and the overlaid history curves.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "Commands.h"
#include "rhizo/common/Communicator.h"
#include "rhizo/input/CaseReader.h"
#include "rhizo/input/MapReader.h"
#include "rhizo/output/RunOutput.h"
#include "rhizo/plugin/PluginManager.h"
#include "rhizo/solver/Solver.h"

#ifndef RHIZO_STUDY_SCRIPT_DIR_SOURCE
#define RHIZO_STUDY_SCRIPT_DIR_SOURCE ""
#endif
#ifndef RHIZO_STUDY_SCRIPT_DIR_INSTALL
#define RHIZO_STUDY_SCRIPT_DIR_INSTALL ""
#endif

namespace rhizo::app {

namespace {

namespace fs = std::filesystem;

const char* kStudyUsage = R"(usage: rhizo study STUDY.yaml [--out DIR]

Runs every variant of a base case in this process and writes, into the
study's output directory (or DIR):
  study.csv                  one row per variant: labels, status, DOFs, increments,
                             Newton iterations, cut-backs, wall time, metrics
  <variant>/                 the variant's own run (history.csv, fields, summary.json)
  accuracy_vs_cost.png/.svg  accuracy metric against wall time, one marker per variant
  curves.png/.svg            the variants' history curves overlaid

STUDY.yaml:
  study:
    base: ../case.yaml              # relative to STUDY.yaml
    combine: product                # product | zip
    variations:
      - {name: scheme, key: interfaces.root_soil.scheme.type, values: [nts, nts_stabilised]}
      - {name: mesh, key: mesh.generate.1.cells, values: [[2, 30], [2, 60]], labels: [coarse, fine]}
      - {name: pair, keys: [KEY1, KEY2], values: [[a1, a2], [b1, b2]]}  # one value sets several keys
    metrics:
      - {name: peak, peak: pull_force}                        # largest |value| of a history column
      - {name: end, value_at: pull_force, time: 1.0}           # value at a time (linear interpolation)
      - {name: peak_error, peak: pull_force, reference: 2.59}  # relative error against a closed form
      - {name: stiffness, initial_slope: pull_force, x: head_uy}  # y/x at the first increment
      - {name: curve_error, curve: pull_force, x: head_uy, reference_csv: ref.csv}  # RMS error vs a CSV curve
    charts:
      accuracy: peak_error          # or a list of metrics: one panel each
      color: scheme                 # the variation that colours the markers and curves
      curves: {x: head_uy, y: pull_force, x_label: "head displacement [m]", y_label: "pull force [N]",
               reference_csv: [ref.csv], reference_label: [closed form],  # one or a list
               zoom_x: 1.0e-3}          # a second panel: x from 0 to zoom_x
  output: {directory: out/study}
Always reported: status, dofs, increments, newton_iterations, cutbacks, wall_seconds.

Variants of different base cases (e.g. a solid root and an embedded truss root):
  - one variation may give 'base:', a list with one case file per value (relative
    to STUDY.yaml); a variant takes the base of its value there, else study.base;
  - a key ending in '?' is optional: it is set in the variants whose base case has
    it and skipped in the others (it must exist in at least one base); every other
    key must exist in the base of every variant that sets it.
    - {name: scheme, key: interfaces.root_soil.scheme, labels: [nts, line_element],
       values: [{type: nts, ...}, {type: line_element, ...}], base: [solid.yaml, embedded.yaml]}
    - {name: mesh, keys: [mesh.generate.0.cells, "bodies.root.root.cells_per_segment?"], ...}
    (quote a key with '?' inside a [...] list: YAML reads '?]' as a token)
A variant that fails (no convergence, or an input error in its case) is a row
with its status and message; the study goes on. Exit status 0 unless the study
file itself is wrong (2).
)";

struct Variation {
  std::string name;
  std::vector<std::string> keys;                 ///< without the optional marker '?'
  std::vector<bool> optional;                    ///< per key: ends in '?' (set only where the base has it)
  std::vector<std::vector<std::string>> values;  ///< per value: one YAML text per key
  std::vector<std::string> labels;
  std::vector<std::string> bases;                ///< per value: a base case file, or empty
  SourceLocation where;
};

struct Metric {
  enum class Kind { peak, value_at, initial_slope, curve } kind = Kind::peak;
  std::string name, column, x_column;
  double time = 0.0;
  std::optional<double> reference;
  std::vector<std::pair<double, double>> reference_curve;
};

struct Variant {
  std::string id;
  std::string base;                 ///< the case file this variant modifies
  std::vector<std::string> labels;  ///< per variation
  std::vector<std::string> overrides;
};

std::string yaml_text(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

std::string slug(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '.') c = '_';
  return s;
}

/// The key path must exist in the base case (a study varies what the case
/// has); a missing key is an input error with "did you mean" (reported when
/// diag is given; without it, only the answer).
bool check_key(const YAML::Node& root, const std::string& key, const SourceLocation& where, Diagnostics* diag) {
  YAML::Node cur = YAML::Clone(root);
  std::stringstream ss(key);
  std::string walked;
  for (std::string part; std::getline(ss, part, '.');) {
    if (cur.IsSequence()) {
      char* end = nullptr;
      const long i = std::strtol(part.c_str(), &end, 10);
      if (*end || i < 0 || i >= static_cast<long>(cur.size())) {
        if (diag) diag->error(where, "override key '" + key + "': '" + walked + "' is a list of " + std::to_string(cur.size()) +
                              " entries; '" + part + "' is not a valid index");
        return false;
      }
      cur = cur[static_cast<std::size_t>(i)];
    } else if (cur.IsMap()) {
      std::vector<std::string> keys;
      for (auto it = cur.begin(); it != cur.end(); ++it) keys.push_back(it->first.as<std::string>());
      if (std::find(keys.begin(), keys.end(), part) == keys.end()) {
        if (diag) diag->error(where, "override key '" + key + "': the base case has no key '" + part + "'" +
                              (walked.empty() ? "" : " in '" + walked + "'") + did_you_mean(part, keys) +
                              "; it has: " + MapReader::join(keys));
        return false;
      }
      cur = cur[part];
    } else {
      if (diag) diag->error(where, "override key '" + key + "': '" + walked + "' is a value, not a map or list");
      return false;
    }
    walked += (walked.empty() ? "" : ".") + part;
  }
  return true;
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (x.empty()) return std::numeric_limits<double>::quiet_NaN();
  if (at <= x.front()) return y.front();
  for (std::size_t i = 1; i < x.size(); ++i)
    if (at <= x[i]) {
      const double s = (at - x[i - 1]) / (x[i] - x[i - 1]);
      return y[i - 1] + s * (y[i] - y[i - 1]);
    }
  return at <= x.back() * (1 + 1e-12) ? y.back() : std::numeric_limits<double>::quiet_NaN();
}

/// Runs one variant in process; returns its history and report.
struct Outcome {
  RunReport report;
  long long dofs = 0;
  std::vector<std::string> columns;
  std::vector<double> times;
  std::vector<std::vector<double>> rows;
  std::string error;
};

Outcome run_variant(const Communicator& comm, const std::string& base, const Variant& v, const std::string& dir,
                    const std::shared_ptr<PluginManager>& plugins) {
  Outcome o;
  CaseOptions options;
  options.overrides = v.overrides;
  options.output_directory = dir;
  options.plugins = plugins;
  try {
    const Model model = read_case(base, options);
    for (const auto& h : model.output.history) o.columns.push_back(h.name);
    Problem problem(model, comm);
    problem.initialise_state();
    RunOutput output(problem, comm, model.output.directory);
    output.write_initial();
    Solver solver(problem, comm);
    o.dofs = problem.n_dofs();
    o.report = solver.run([&](const IncrementReport& inc) {
      output.on_increment(inc);
      o.times.push_back(inc.time);
      o.rows.push_back(output.history_values());
    });
    output.finish(o.report);
  } catch (const InputError& e) {
    o.error = e.what();
    o.report.status = RunStatus::not_converged;
  } catch (const std::exception& e) {
    o.error = e.what();
    o.report.status = RunStatus::not_converged;
  }
  return o;
}

double metric_value(const Metric& m, const Outcome& o) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto col = [&](const std::string& name) -> int {
    for (std::size_t i = 0; i < o.columns.size(); ++i)
      if (o.columns[i] == name) return static_cast<int>(i);
    return -1;
  };
  const int c = col(m.column);
  if (c < 0 || o.rows.empty()) return nan;
  std::vector<double> y;
  for (const auto& r : o.rows) y.push_back(r[static_cast<std::size_t>(c)]);
  double value = nan;
  switch (m.kind) {
    case Metric::Kind::peak: {
      value = y.front();
      for (double v : y)
        if (std::abs(v) > std::abs(value)) value = v;
      break;
    }
    case Metric::Kind::value_at:
      value = interpolate(o.times, y, m.time);
      break;
    case Metric::Kind::initial_slope: {
      // The secant y/x of the first increment that moved x (the initial
      // stiffness when the first increment is still elastic).
      const int xc = col(m.x_column);
      if (xc < 0) return nan;
      for (std::size_t i = 0; i < o.rows.size(); ++i)
        if (const double x = o.rows[i][static_cast<std::size_t>(xc)]; x != 0.0) {
          value = y[i] / x;
          break;
        }
      break;
    }
    case Metric::Kind::curve: {
      // RMS of (y - y_ref(x)) over the reference's range, relative to the
      // reference's largest |y|.
      const int xc = col(m.x_column);
      if (xc < 0 || m.reference_curve.size() < 2) return nan;
      std::vector<double> rx, ry;
      for (const auto& [a, b] : m.reference_curve) {
        rx.push_back(a);
        ry.push_back(b);
      }
      double sum = 0.0, scale = 0.0;
      int n = 0;
      for (std::size_t i = 0; i < o.rows.size(); ++i) {
        const double x = o.rows[i][static_cast<std::size_t>(xc)];
        if (x < rx.front() || x > rx.back()) continue;
        const double d = y[i] - interpolate(rx, ry, x);
        sum += d * d;
        ++n;
      }
      for (double v : ry) scale = std::max(scale, std::abs(v));
      return n > 0 && scale > 0 ? std::sqrt(sum / n) / scale : nan;
    }
  }
  if (m.reference) return std::abs(value - *m.reference) / std::max(std::abs(*m.reference), 1e-300);
  return value;
}

std::string find_chart_script() {
  for (const fs::path d : {RHIZO_STUDY_SCRIPT_DIR_SOURCE, RHIZO_STUDY_SCRIPT_DIR_INSTALL})
    if (fs::exists(d / "study_charts.py")) return (d / "study_charts.py").string();
  return {};
}

}  // namespace

int cmd_study(const Communicator& comm, const Args& args) {
  std::string file, out_dir;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--help" || args[i] == "-h") {
      if (comm.is_root()) std::fputs(kStudyUsage, stdout);
      return 0;
    }
    if (args[i] == "--out" && i + 1 < args.size()) out_dir = args[++i];
    else if (file.empty() && !args[i].empty() && args[i][0] != '-') file = args[i];
    else {
      if (comm.is_root()) std::fprintf(stderr, "rhizo: unexpected argument '%s'\n%s", args[i].c_str(), kStudyUsage);
      return 2;
    }
  }
  if (file.empty()) {
    if (comm.is_root()) std::fputs(kStudyUsage, stderr);
    return 2;
  }

  // 1. The study file.
  Diagnostics diag;
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    diag.error(SourceLocation{file, e.mark.line + 1, e.mark.column + 1}, e.msg);
    throw InputError(diag);
  }
  MapReader top(file, root, "", diag);
  MapReader st(file, top.get("study"), "study", diag);
  if (!st.valid()) top.error_here("missing section 'study' (base, variations, metrics)");
  const std::string base_rel = st.text("base", std::string()).value();
  const fs::path study_dir = fs::path(file).parent_path();
  const std::string combine = st.text("combine", "product", false, {"product", "zip"}).value();
  // Base cases by path, read once: study.base and any per-value bases.
  std::map<std::string, YAML::Node> base_yaml;
  const auto load_base = [&](const std::string& rel, const YAML::Node& at) -> std::string {
    const std::string path = (study_dir / rel).lexically_normal().string();
    if (base_yaml.count(path)) return path;
    try {
      base_yaml[path] = YAML::LoadFile(path);
    } catch (const std::exception& e) {
      st.error(at, "cannot read the base case '" + path + "': " + e.what());
      base_yaml[path] = YAML::Node();
    }
    return path;
  };
  const std::string base = base_rel.empty() ? std::string() : load_base(base_rel, st.get("base"));
  std::vector<Variation> variations;
  int base_variation = -1;
  const YAML::Node vars = st.get("variations");
  if (!vars || !vars.IsSequence() || vars.size() == 0) st.error_here("'variations' must be a non-empty list");
  for (std::size_t i = 0; vars && vars.IsSequence() && i < vars.size(); ++i) {
    MapReader vr(file, vars[i], "variation " + std::to_string(i + 1), diag);
    Variation v;
    v.name = vr.text("name", "v" + std::to_string(i + 1)).value();
    std::vector<std::string> raw_keys;
    if (vr.has("key")) raw_keys.push_back(vr.text("key", std::string()).value());
    if (const YAML::Node ks = vr.get("keys"); ks && ks.IsSequence())
      for (const auto& k : ks) raw_keys.push_back(k.as<std::string>());
    for (std::string k : raw_keys) {
      const bool opt = !k.empty() && k.back() == '?';
      if (opt) k.pop_back();
      v.keys.push_back(k);
      v.optional.push_back(opt);
    }
    v.where = location_of(file, vr.get(vr.has("key") ? "key" : "keys"));
    if (v.keys.empty()) vr.error_here("give 'key: PATH' (or 'keys: [PATH, ...]' with a list of values per entry)");
    const YAML::Node values = vr.get("values");
    if (!values || !values.IsSequence() || values.size() == 0) vr.error_here("'values' must be a non-empty list");
    for (std::size_t k = 0; values && values.IsSequence() && k < values.size(); ++k) {
      std::vector<std::string> texts;
      if (v.keys.size() == 1) texts.push_back(yaml_text(values[k]));
      else if (values[k].IsSequence() && values[k].size() == v.keys.size())
        for (const auto& x : values[k]) texts.push_back(yaml_text(x));
      else vr.error(values[k], "with " + std::to_string(v.keys.size()) + " keys, each value is a list of as many");
      v.values.push_back(texts);
      v.labels.push_back(values[k].IsScalar() ? values[k].Scalar() : yaml_text(values[k]));
    }
    if (const YAML::Node ls = vr.get("labels")) {
      if (!ls.IsSequence() || ls.size() != v.values.size())
        vr.error(ls, "'labels' must list one label per value");
      else
        for (std::size_t k = 0; k < ls.size(); ++k) v.labels[k] = ls[k].as<std::string>();
    }
    if (const YAML::Node bs = vr.get("base")) {
      if (base_variation >= 0)
        vr.error(bs, "only one variation may give per-value base cases (variation " +
                         std::to_string(base_variation + 1) + " does)");
      else if (!bs.IsSequence() || bs.size() != v.values.size())
        vr.error(bs, "'base' must list one case file per value (" + std::to_string(v.values.size()) + ")");
      else {
        base_variation = static_cast<int>(i);
        for (const auto& b : bs) v.bases.push_back(load_base(b.as<std::string>(), b));
      }
    }
    vr.finish();
    variations.push_back(std::move(v));
  }
  if (base_rel.empty() && base_variation < 0)
    st.error_here("missing the base case: give 'base: CASE.yaml', or 'base:' per value in one variation");
  std::vector<Metric> metrics;
  if (const YAML::Node ms = st.get("metrics")) {
    for (std::size_t i = 0; ms.IsSequence() && i < ms.size(); ++i) {
      MapReader mr(file, ms[i], "metric " + std::to_string(i + 1), diag);
      Metric m;
      m.name = mr.text("name", std::nullopt, true).value_or("m" + std::to_string(i + 1));
      if (mr.has("peak")) m.column = mr.text("peak", std::string()).value();
      else if (mr.has("value_at")) {
        m.kind = Metric::Kind::value_at;
        m.column = mr.text("value_at", std::string()).value();
        m.time = mr.real("time", std::nullopt, Range::any(), true).value_or(0.0);
      } else if (mr.has("initial_slope")) {
        m.kind = Metric::Kind::initial_slope;
        m.column = mr.text("initial_slope", std::string()).value();
        m.x_column = mr.text("x", std::nullopt, true).value_or("");
      } else if (mr.has("curve")) {
        m.kind = Metric::Kind::curve;
        m.column = mr.text("curve", std::string()).value();
        m.x_column = mr.text("x", std::nullopt, true).value_or("");
        const auto csv = mr.text("reference_csv", std::nullopt, true);
        if (csv) {
          std::ifstream in(fs::path(file).parent_path() / *csv);
          if (!in) mr.error(mr.get("reference_csv"), "cannot read '" + *csv + "'");
          for (std::string line; std::getline(in, line);) {
            double a = 0, b = 0;
            if (std::sscanf(line.c_str(), "%lf,%lf", &a, &b) == 2) m.reference_curve.emplace_back(a, b);
          }
        }
      } else {
        mr.error_here("give one of 'peak: COLUMN', 'value_at: COLUMN' (with 'time'), 'initial_slope: COLUMN' (with 'x'), "
                      "'curve: COLUMN' (with 'x', 'reference_csv')");
      }
      if (mr.has("reference")) m.reference = mr.real("reference", std::nullopt).value();
      mr.finish();
      metrics.push_back(std::move(m));
    }
  }
  std::string accuracy, color, curve_x, curve_y, curve_reference, curve_reference_label, curve_x_label,
      curve_y_label, curve_zoom;
  if (YAML::Node ch = st.get("charts")) {
    MapReader cr(file, ch, "study.charts", diag);
    if (const YAML::Node acc = cr.get("accuracy"); acc && acc.IsSequence())
      for (const auto& a : acc) accuracy += (accuracy.empty() ? "" : ",") + a.as<std::string>();
    else
      accuracy = cr.text("accuracy", std::string()).value();
    color = cr.text("color", std::string()).value();
    if (YAML::Node cv = cr.get("curves")) {
      MapReader cvr(file, cv, "study.charts.curves", diag);
      curve_x = cvr.text("x", std::string()).value();
      curve_y = cvr.text("y", std::string()).value();
      // One reference curve or a list, with a label each.
      const auto list = [](const YAML::Node& n) {
        std::vector<std::string> out;
        if (n && n.IsSequence())
          for (const auto& x : n) out.push_back(x.as<std::string>());
        else if (n && n.IsScalar())
          out.push_back(n.Scalar());
        return out;
      };
      for (const auto& ref : list(cvr.get("reference_csv"))) {
        const std::string path = (study_dir / ref).lexically_normal().string();
        if (!fs::exists(path)) cvr.error(cvr.get("reference_csv"), "cannot read '" + path + "'");
        curve_reference += (curve_reference.empty() ? "" : "|") + path;
      }
      for (const auto& l : list(cvr.get("reference_label")))
        curve_reference_label += (curve_reference_label.empty() ? "" : "|") + l;
      curve_x_label = cvr.text("x_label", std::string()).value();
      curve_y_label = cvr.text("y_label", std::string()).value();
      if (cvr.has("zoom_x")) curve_zoom = yaml_text(cvr.get("zoom_x"));
      cvr.finish();
    }
    cr.finish();
  }
  st.finish();
  std::string directory = "out/study";
  if (YAML::Node o = top.get("output")) {
    MapReader orr(file, o, "output", diag);
    directory = orr.text("directory", directory).value();
    orr.finish();
  }
  top.finish();
  if (combine == "zip")
    for (const auto& v : variations)
      if (v.values.size() != variations.front().values.size())
        diag.error(SourceLocation{file, 0, 0}, "combine: zip needs variations of equal length ('" + v.name + "' has " +
                                                   std::to_string(v.values.size()) + ")");
  if (!diag.empty()) throw InputError(diag);
  if (!out_dir.empty()) directory = out_dir;

  // 2. The variants (each override key checked against the variant's base).
  std::vector<Variant> variants;
  std::set<std::string> reported;
  const std::size_t nv = variations.size();
  std::vector<std::size_t> index(nv, 0);
  const std::size_t count = combine == "zip" ? variations.front().values.size() : [&] {
    std::size_t n = 1;
    for (const auto& v : variations) n *= v.values.size();
    return n;
  }();
  for (std::size_t c = 0; c < count; ++c) {
    std::size_t rest = c;
    for (std::size_t k = nv; k-- > 0;) {
      index[k] = combine == "zip" ? c : rest % variations[k].values.size();
      if (combine != "zip") rest /= variations[k].values.size();
    }
    Variant v;
    v.base = base_variation >= 0 ? variations[static_cast<std::size_t>(base_variation)]
                                       .bases[index[static_cast<std::size_t>(base_variation)]]
                                 : base;
    const YAML::Node& by = base_yaml[v.base];
    for (std::size_t k = 0; k < nv; ++k) {
      const Variation& var = variations[k];
      v.labels.push_back(var.labels[index[k]]);
      for (std::size_t j = 0; j < var.keys.size(); ++j) {
        if (by && !check_key(by, var.keys[j], var.where, nullptr)) {
          if (var.optional[j]) continue;  // not in this base: skipped
          if (reported.insert(var.keys[j] + "\n" + v.base).second) {
            Diagnostics one;
            check_key(by, var.keys[j], var.where, &one);
            for (const auto& d : one.errors())
              diag.error(d.where, d.message + (base_variation >= 0 ? " (base '" + v.base + "')" : ""));
          }
          continue;
        }
        v.overrides.push_back(var.keys[j] + "=" + var.values[index[k]][j]);
      }
      v.id += (v.id.empty() ? "" : "__") + slug(var.name + "-" + var.labels[index[k]]);
    }
    variants.push_back(std::move(v));
  }
  // An optional key must be in at least one base (else it is a typo).
  for (const auto& var : variations)
    for (std::size_t j = 0; j < var.keys.size(); ++j)
      if (var.optional[j]) {
        bool anywhere = false;
        for (const auto& [path, y] : base_yaml) anywhere = anywhere || (y && check_key(y, var.keys[j], var.where, nullptr));
        if (!anywhere && !base_yaml.empty() && base_yaml.begin()->second)
          check_key(base_yaml.begin()->second, var.keys[j], var.where, &diag);
      }
  if (!diag.empty()) throw InputError(diag);

  // 3. Run them (one plugin registry for every variant: each library is
  // loaded once); 4. the table.
  const auto plugins = std::make_shared<PluginManager>();
  fs::create_directories(directory);
  std::ofstream csv;
  if (comm.is_root()) {
    csv.open(directory + "/study.csv");
    csv << "variant";
    for (const auto& v : variations) csv << ',' << v.name;
    csv << ",status,dofs,increments,newton_iterations,cutbacks,wall_seconds";
    for (const auto& m : metrics) csv << ',' << m.name;
    csv << ",directory,message\n";
  }
  int n_failed = 0;
  for (std::size_t i = 0; i < variants.size(); ++i) {
    const Variant& v = variants[i];
    if (comm.is_root())
      std::fprintf(stderr, "rhizo study: variant %zu/%zu  %s\n", i + 1, variants.size(), v.id.c_str());
    const std::string dir = directory + "/" + v.id;
    const Outcome o = run_variant(comm, v.base, v, dir, plugins);
    const bool ok = o.report.status == RunStatus::completed;
    n_failed += ok ? 0 : 1;
    if (!comm.is_root()) continue;
    std::fprintf(stderr, "rhizo study:   %s in %.2f s, %d Newton iterations, %d cut-backs%s%s\n",
                 ok ? "completed" : "FAILED", o.report.wall_seconds, o.report.newton_iterations, o.report.cutbacks,
                 ok ? "" : ": ", ok ? "" : (o.error.empty() ? o.report.message : o.error).c_str());
    csv << v.id;
    for (const auto& l : v.labels) csv << ",\"" << l << '"';
    csv << ',' << (ok ? "completed" : o.error.empty() ? "not_converged" : "error") << ',' << o.dofs << ','
        << o.report.increments << ',' << o.report.newton_iterations << ',' << o.report.cutbacks << ','
        << o.report.wall_seconds;
    char buf[64];
    for (const auto& m : metrics) {
      std::snprintf(buf, sizeof buf, "%.10g", metric_value(m, o));
      csv << ',' << buf;
    }
    std::string msg = o.error.empty() ? o.report.message : o.error;
    for (char& ch : msg)
      if (ch == '"' || ch == '\n') ch = '\'';
    csv << ',' << v.id << ",\"" << msg << "\"\n";
    csv.flush();
  }
  if (!comm.is_root()) return 0;
  csv.close();
  std::fprintf(stderr, "rhizo study: %zu variants, %d failed; table in %s/study.csv\n", variants.size(), n_failed,
               directory.c_str());

  // 5. Charts (matplotlib). Missing Python or matplotlib is a warning: the table stands.
  const std::string script = find_chart_script();
  if (script.empty()) {
    std::fprintf(stderr, "rhizo study: warning: study_charts.py not found; no charts\n");
    return 0;
  }
  const char* python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  std::string cmd = std::string(python) + " '" + script + "' '" + directory + "' --accuracy '" + accuracy +
                    "' --color '" + color + "' --curve-x '" + curve_x + "' --curve-y '" + curve_y + "'";
  if (!curve_reference.empty())
    cmd += " --curve-reference '" + curve_reference + "' --curve-reference-label '" + curve_reference_label + "'";
  if (!curve_x_label.empty()) cmd += " --curve-x-label '" + curve_x_label + "'";
  if (!curve_y_label.empty()) cmd += " --curve-y-label '" + curve_y_label + "'";
  if (!curve_zoom.empty()) cmd += " --curve-zoom '" + curve_zoom + "'";
  if (std::system(cmd.c_str()) != 0)
    std::fprintf(stderr, "rhizo study: warning: the charts failed (needs python3-matplotlib): %s\n", cmd.c_str());
  return 0;
}

}  // namespace rhizo::app
