// RSML reader; the format and the conventions are described in Rsml.h.
#include "rhizo/mesh/Rsml.h"

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "rhizo/mesh/Mesh.h"

namespace rhizo {

namespace {

using boost::property_tree::ptree;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r\n") - a + 1);
}

std::optional<double> number(const std::string& text) {
  const std::string t = trim(text);
  if (t.empty()) return std::nullopt;
  try {
    std::size_t used = 0;
    const double v = std::stod(t, &used);
    if (used != t.size()) return std::nullopt;
    return v;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

/// Metres per unit of the RSML `unit` element; nullopt if unknown.
std::optional<double> metres_per(const std::string& unit) {
  static const std::map<std::string, double> k = {
      {"m", 1.0},        {"meter", 1.0},     {"metre", 1.0},      {"cm", 1e-2},  {"centimeter", 1e-2},
      {"centimetre", 1e-2}, {"mm", 1e-3},    {"millimeter", 1e-3}, {"millimetre", 1e-3},
      {"um", 1e-6},      {"\xC2\xB5m", 1e-6}, {"micron", 1e-6},   {"micrometer", 1e-6},
      {"inch", 0.0254},  {"in", 0.0254},     {"inches", 0.0254}};
  const auto it = k.find(lower(trim(unit)));
  if (it == k.end()) return std::nullopt;
  return it->second;
}

/// The child element named `a` or `b` (XML names are case-sensitive;
/// RSML writers differ in case).
const ptree* child(const ptree& t, const char* a, const char* b = nullptr) {
  if (auto c = t.get_child_optional(a)) return &*c;
  if (b)
    if (auto c = t.get_child_optional(b)) return &*c;
  return nullptr;
}

std::string attribute(const ptree& t, const char* name) { return t.get<std::string>(std::string("<xmlattr>.") + name, ""); }

class Reader {
public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  RsmlSystem read() {
    ptree doc;
    try {
      boost::property_tree::read_xml(path_, doc, boost::property_tree::xml_parser::trim_whitespace);
    } catch (const boost::property_tree::xml_parser_error& e) {
      const std::string where = e.line() > 0 ? ":" + std::to_string(e.line()) : "";
      throw MeshError(path_ + where + ": not readable as XML: " + e.message());
    }
    const ptree* rsml = child(doc, "rsml");
    if (!rsml) fail("no <rsml> element: not an RSML file");
    // Metadata: the unit and the resolution.
    double resolution = 1.0;
    if (const ptree* meta = child(*rsml, "metadata")) {
      system_.unit = trim(meta->get<std::string>("unit", ""));
      const std::string res = meta->get<std::string>("resolution", "");
      if (!trim(res).empty()) {
        const auto r = number(res);
        if (!r || !(*r > 0.0) || !std::isfinite(*r))
          fail("<resolution> '" + trim(res) + "' is not a positive number");
        resolution = *r;
      }
    }
    if (system_.unit.empty()) fail("no <unit> in <metadata>: the length of a coordinate is unknown");
    const auto m = metres_per(system_.unit);
    if (!m)
      fail("unknown unit '" + system_.unit + "' (expected m, cm, mm, um or inch" +
           (lower(system_.unit).find("pixel") != std::string::npos
                ? "; a tracing in pixels needs its physical unit and resolution, e.g. <unit>inch</unit> "
                  "<resolution>300</resolution>"
                : "") +
           ")");
    system_.metres_per_unit = *m / resolution;
    const ptree* scene = child(*rsml, "scene");
    if (!scene) fail("no <scene> element");
    int plant_index = 0;
    for (const auto& [name, plant] : *scene) {
      if (name != "plant") continue;
      ++plant_index;
      int root_index = 0;
      for (const auto& [rname, root] : plant)
        if (rname == "root") read_root(root, -1, 0, plant_index, ++root_index);
    }
    if (system_.roots.empty()) fail("no root with a polyline of two points or more");
    return system_;
  }

private:
  [[noreturn]] void fail(const std::string& what) const { throw MeshError(path_ + ": " + what); }

  void read_root(const ptree& root, int parent, int order, int plant, int index) {
    RsmlRoot r;
    r.id = attribute(root, "ID");
    if (r.id.empty()) r.id = attribute(root, "id");
    const std::string name = "root '" + (r.id.empty() ? "plant " + std::to_string(plant) + " root " + std::to_string(index) : r.id) + "'";
    if (r.id.empty()) r.id = "plant " + std::to_string(plant) + " root " + std::to_string(index);
    r.parent = parent;
    r.order = order;
    // A top-level root that names a parent node is a lateral whose parent
    // is missing.
    if (parent < 0) {
      if (const ptree* props = child(root, "properties")) {
        const ptree* pn = child(*props, "parent-node", "parentNode");
        if (pn) {
          const auto v = number(pn->get<std::string>("<xmlattr>.value", pn->data()));
          if (v && *v >= 0)
            fail(name + " is a lateral (parent-node " + trim(pn->get<std::string>("<xmlattr>.value", pn->data())) +
                 ") with no parent root around it");
        }
      }
    }
    // Geometry.
    const ptree* geometry = child(root, "geometry");
    const ptree* polyline = geometry ? child(*geometry, "polyline") : nullptr;
    if (polyline) {
      for (const auto& [pname, point] : *polyline) {
        if (pname != "point" && pname != "Point") continue;
        Vec3 X = Vec3::Zero();
        const char* axes[3] = {"x", "y", "z"};
        for (int c = 0; c < 3; ++c) {
          std::string text = attribute(point, axes[c]);
          if (text.empty()) text = point.get<std::string>(axes[c], "");  // <point><x>..</x></point>
          if (text.empty()) {
            if (c < 2) fail(name + ": point " + std::to_string(r.points.size() + 1) + " has no " + axes[c]);
            continue;
          }
          const auto v = number(text);
          if (!v || !std::isfinite(*v))
            fail(name + ": point " + std::to_string(r.points.size() + 1) + ": " + axes[c] + " = '" + text +
                 "' is not a number");
          X[c] = *v * system_.metres_per_unit;
          if (c == 2) system_.dim = 3;
        }
        r.points.push_back(X);
      }
    }
    const int self = static_cast<int>(system_.roots.size());
    const bool usable = r.points.size() >= 2;
    if (usable) {
      // Diameter or radius, sampled at the points.
      if (const ptree* functions = child(root, "functions")) {
        for (const auto& [fname, f] : *functions) {
          if (fname != "function" && fname != "functions") continue;
          const std::string fn = lower(attribute(f, "name"));
          if (fn != "diameter" && fn != "radius") continue;
          std::vector<double> samples;
          for (const auto& [sname, s] : f) {
            if (sname != "sample") continue;
            const std::string text = s.get<std::string>("<xmlattr>.value", s.data());
            const auto v = number(text);
            if (!v || !std::isfinite(*v))
              fail(name + ": " + fn + " sample " + std::to_string(samples.size() + 1) + " '" + trim(text) +
                   "' is not a number");
            if (*v < 0.0)
              fail(name + ": " + fn + " sample " + std::to_string(samples.size() + 1) + " is negative (" + trim(text) + ")");
            samples.push_back(*v * system_.metres_per_unit * (fn == "diameter" ? 0.5 : 1.0));
          }
          if (samples.size() != r.points.size())
            fail(name + ": its " + fn + " function has " + std::to_string(samples.size()) + " samples for " +
                 std::to_string(r.points.size()) + " points");
          r.radius = std::move(samples);
          break;
        }
      }
      // Where it branches off: the parent's nearest point.
      if (parent >= 0) {
        const RsmlRoot& p = system_.roots[static_cast<std::size_t>(parent)];
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k < p.points.size(); ++k) {
          const double d = (p.points[k] - r.points.front()).norm();
          if (d < best) {
            best = d;
            r.parent_node = static_cast<int>(k);
          }
        }
      }
      system_.roots.push_back(std::move(r));
    }
    // Laterals: nested roots. A root without a usable polyline passes its
    // laterals on to its own parent.
    int lateral = 0;
    for (const auto& [cname, c] : root)
      if (cname == "root") read_root(c, usable ? self : parent, usable ? order + 1 : order, plant, ++lateral);
  }

  std::string path_;
  RsmlSystem system_;
};

}  // namespace

RsmlSystem read_rsml(const std::string& path) { return Reader(path).read(); }

}  // namespace rhizo
