// RSML import (issue 16; Lobet et al. 2015, Plant Physiology 167:617): the
// reader on files in the two styles that the CPlantBox repository's RSML
// holds (SmartRoot tracings in image pixels with a unit and a resolution,
// and MRI tracings in cm with x, y, z), and its errors. The files are in
// tests/data/rsml; their coordinates are chosen so that every length below
// is exact.
#include <gtest/gtest.h>

#include <string>

#include "rhizo/mesh/Mesh.h"
#include "rhizo/mesh/Rsml.h"

namespace rhizo {
namespace {

const std::string kDir = std::string(RHIZO_TEST_DATA_DIR) + "/rsml/";

TEST(Rsml, SmartRootPixelsBecomeMetresThroughUnitAndResolution) {
  const RsmlSystem s = read_rsml(kDir + "straight_2d_smartroot.rsml");
  EXPECT_EQ(s.dim, 2);
  EXPECT_EQ(s.unit, "mm");
  EXPECT_DOUBLE_EQ(s.metres_per_unit, 1e-4);  // mm / 10 pixels per mm
  ASSERT_EQ(s.roots.size(), 1u);
  const RsmlRoot& r = s.roots[0];
  EXPECT_EQ(r.id, "primary-1");
  EXPECT_EQ(r.parent, -1);
  ASSERT_EQ(r.points.size(), 4u);
  EXPECT_NEAR(r.points[0][0], 0.05, 1e-15);
  EXPECT_NEAR(r.points[0][1], 0.012, 1e-15);
  EXPECT_NEAR((r.points[3] - r.points[0]).norm(), 0.03, 1e-15);  // 300 px at 10 px/mm
  ASSERT_EQ(r.radius.size(), 4u);
  EXPECT_NEAR(r.radius[2], 1e-3, 1e-16);  // diameter 20 px = 2 mm
}

TEST(Rsml, MriStyleThreeDimensionalFileWithRadiusFunction) {
  const RsmlSystem s = read_rsml(kDir + "straight_3d_mri.rsml");
  EXPECT_EQ(s.dim, 3);
  ASSERT_EQ(s.roots.size(), 1u);
  EXPECT_NEAR(s.roots[0].points[2][1], -0.03, 1e-15);
  EXPECT_NEAR(s.roots[0].radius[1], 1e-3, 1e-16);  // a radius function, not a diameter
}

TEST(Rsml, LateralsKnowTheirParentAndTheNearestParentNode) {
  const RsmlSystem s = read_rsml(kDir + "tapered_branched_3d.rsml");
  ASSERT_EQ(s.roots.size(), 3u);
  EXPECT_EQ(s.roots[0].id, "tap");
  EXPECT_EQ(s.roots[1].id, "lat1");
  EXPECT_EQ(s.roots[1].parent, 0);
  EXPECT_EQ(s.roots[1].parent_node, 1);  // the tap root's point at y = -10 mm, 0.2 mm away
  EXPECT_EQ(s.roots[1].order, 1);
  EXPECT_EQ(s.roots[2].parent, 1);
  EXPECT_EQ(s.roots[2].parent_node, 1);
  EXPECT_EQ(s.roots[2].order, 2);
  EXPECT_NEAR(s.roots[0].radius.front(), 1.5e-3, 1e-15);
  EXPECT_NEAR(s.roots[0].radius.back(), 0.5e-3, 1e-15);
}

void expect_error(const std::string& file, const std::string& part) {
  try {
    read_rsml(kDir + "bad/" + file);
    FAIL() << file << ": no error";
  } catch (const MeshError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file), std::string::npos) << what;
    EXPECT_NE(what.find(part), std::string::npos) << what;
  }
}

TEST(Rsml, MalformedFilesAreErrorsThatNameTheFileAndTheRoot) {
  expect_error("no_polyline.rsml", "no root with a polyline of two points or more");
  expect_error("negative_diameter.rsml", "root 'r1': diameter sample 2 is negative");
  expect_error("pixel_units.rsml", "unknown unit 'pixel'");
  expect_error("orphan_lateral.rsml", "root 'lateral-7' is a lateral (parent-node 3) with no parent root");
  expect_error("samples_mismatch.rsml", "root 'r1': its diameter function has 2 samples for 3 points");
  expect_error("not_xml.rsml", "not readable as XML");
  expect_error("missing.rsml", "missing.rsml");
}

}  // namespace
}  // namespace rhizo
