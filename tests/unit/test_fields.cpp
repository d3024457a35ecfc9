// External scalar fields (core/include/rhizo/model/Field.h; design §3
// `fields:`): each type against its definition, by hand.
//   table: piecewise linear in time, constant outside the table;
//   expression: muparser in x, y, z, t;
//   nodal: the node's value at a node, the shape-function interpolation in an element.
#include <gtest/gtest.h>

#include <stdexcept>

#include "rhizo/model/Field.h"

namespace {

using rhizo::Vec3;

TEST(Fields, ConstantIsTheSameEverywhereAndAlways) {
  const auto f = rhizo::make_constant_field(2.5e4);
  EXPECT_EQ(f->value(Vec3(1, 2, 3), 7.0), 2.5e4);
  EXPECT_EQ(f->at_node(4, Vec3::Zero(), -1.0), 2.5e4);
}

TEST(Fields, TableIsPiecewiseLinearInTimeAndConstantOutside) {
  const auto f = rhizo::make_table_field({0, 5, 10}, {0, 2.0e4, 5.0e3});
  const Vec3 X(0.3, 0.1, 0);
  EXPECT_EQ(f->value(X, -1.0), 0.0);
  EXPECT_EQ(f->value(X, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(f->value(X, 2.5), 1.0e4);
  EXPECT_DOUBLE_EQ(f->value(X, 5.0), 2.0e4);
  EXPECT_DOUBLE_EQ(f->value(X, 8.0), 2.0e4 + 0.6 * (5.0e3 - 2.0e4));
  EXPECT_EQ(f->value(X, 10.0), 5.0e3);
  EXPECT_EQ(f->value(X, 1.0e9), 5.0e3);
}

TEST(Fields, TableTimesMustIncrease) {
  EXPECT_THROW(rhizo::make_table_field({0, 10, 5}, {0, 1, 2}), std::invalid_argument);
  EXPECT_THROW(rhizo::make_table_field({0, 0}, {0, 1}), std::invalid_argument);
  EXPECT_THROW(rhizo::make_table_field({0, 1}, {0}), std::invalid_argument);
  EXPECT_EQ(rhizo::make_table_field({3}, {7})->value(Vec3::Zero(), 0.0), 7.0);
}

TEST(Fields, ExpressionInReferenceCoordinatesAndTime) {
  const auto f = rhizo::make_expression_field(rhizo::Expression("1e3 * (x + 2 * y + 3 * z) + 10 * t"));
  EXPECT_DOUBLE_EQ(f->value(Vec3(0.1, 0.2, 0.3), 4.0), 1e3 * 1.4 + 40.0);
}

TEST(Fields, NodalValuesAtNodesAndInsideElements) {
  const std::vector<Vec3> X = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  const auto f = rhizo::make_nodal_field({1.0, 2.0, 4.0, 8.0}, X, "test");
  EXPECT_EQ(f->at_node(2, X[2], 0.0), 4.0);
  const int nodes[4] = {0, 1, 2, 3};
  const double N[4] = {0.25, 0.25, 0.25, 0.25};  // the centre of the square
  EXPECT_DOUBLE_EQ(f->in_element(nodes, N, Vec3(0.5, 0.5, 0), 0.0), 15.0 / 4.0);
  EXPECT_EQ(f->value(Vec3(0.9, 0.1, 0), 0.0), 2.0) << "away from the mesh topology: the nearest node";
}

}  // namespace
