// RSML, the Root System Markup Language (Lobet et al. 2015, "Root System
// Markup Language: toward a unified root architecture description
// language", Plant Physiology 167:617-627), read into root polylines.
//
// An RSML file holds plants; each plant holds roots; a root holds one
// polyline (points with x, y and optionally z), functions sampled at the
// polyline's points (among them "diameter" or "radius"), and its laterals as
// nested <root> elements. The reader keeps, per root: the points in metres,
// the radius at each point, its parent and where it branches off.
//
// Units: a coordinate or function sample v is in `unit` / `resolution`
// (metadata), so its length is v / resolution * unit: SmartRoot writes
// pixels with unit "inch" and resolution 300 (dpi); MRI tracings write "cm"
// with resolution 1. Units: m, cm, mm, um (or µm, micron), inch. A file in
// "pixel" without a physical unit is an error.
//
// Branching: a lateral starts at its parent's node nearest to the lateral's
// first point (the `parent_node` below); the root builder joins it there.
//
// Accepted spellings: <point> or <Point>; <function> or <functions>; a
// sample as text (<sample>0.5</sample>) or as an attribute
// (<sample value="0.5"/>).
#pragma once

#include <string>
#include <vector>

#include "rhizo/sdk/Tensor.h"

namespace rhizo {

struct RsmlRoot {
  std::string id;                ///< the ID attribute, else "plant P root R"
  std::vector<Vec3> points;      ///< [m], z = 0 in a 2-D file
  std::vector<double> radius;    ///< [m] per point; empty if the root has no diameter or radius function
  int parent = -1;               ///< index of the parent root in RsmlSystem::roots, -1 for a primary root
  int parent_node = -1;          ///< the parent's point nearest to this root's first point
  int order = 0;                 ///< 0 primary, 1 first-order lateral, ...
};

struct RsmlSystem {
  int dim = 2;                   ///< 3 if any point has a z coordinate
  std::string unit;              ///< as written in the file
  double metres_per_unit = 1.0;  ///< the length of one coordinate unit, resolution included
  std::vector<RsmlRoot> roots;   ///< parents before their laterals
};

/// Reads `path`. Throws MeshError naming the file and the root (its ID) for
/// a file that is not RSML, has no polyline, an unknown unit, a negative or
/// non-finite diameter, a function whose samples do not match the points.
RsmlSystem read_rsml(const std::string& path);

}  // namespace rhizo
