// Point location in a block of solid cells (issue 5, embedded roots): for
// each point, the cell that contains it and its natural coordinates there,
// by the inverse isoparametric map (Newton on x(xi) = sum_a N_a(xi) X_a;
// exact in one step for tri3/tet4). Candidate cells come from a uniform grid
// of bins over the cells' bounding boxes (built in O(n), O(1) per point on
// average; never all pairs).
#pragma once

#include <array>
#include <span>
#include <vector>

#include "rhizo/fem/Shape.h"
#include "rhizo/mesh/Mesh.h"

namespace rhizo {

struct EmbeddedPoint {
  int cell = -1;                      ///< element of the block, -1 if no cell contains the point
  std::array<double, 3> xi{};         ///< natural coordinates in it
  std::array<double, kMaxNodes> N{};  ///< shape functions at xi
};

/// Locates `points` (reference coordinates) in `block`'s cells. A point on a
/// cell boundary belongs to one of the cells that share it (within a
/// relative tolerance of 1e-8 in natural coordinates).
std::vector<EmbeddedPoint> locate_points(const Mesh& mesh, const ElementBlock& block, std::span<const Vec3> points);

}  // namespace rhizo
