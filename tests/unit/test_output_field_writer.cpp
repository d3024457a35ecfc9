// Requirement: fields.h5 + fields.xdmf form a pair ParaView reads (design §3):
// the XDMF is well-formed XML (Version 2.0, a temporal collection of spatial
// collections, one uniform grid per element block), every HDF DataItem names
// a dataset of fields.h5 with exactly the shape it declares, attribute sizes
// match the nodes or the cells of their grid, the stored values are those
// given (symmetric tensors in XDMF's Tensor6 order, odd component counts split
// into scalars), and the pair is consistent after every frame. A contact
// interface is its own Polyvertex grid over its points (the slave nodes at
// their reference positions) with point data, in every frame.
//
// The XDMF is read with the small XML parser below and the HDF5 file with
// rhizo::read_hdf5_dataset, so the test runs nothing external. With
// RHIZO_OUTPUT_TEST_DIR set, each test writes into $RHIZO_OUTPUT_TEST_DIR/<test>
// and keeps it, e.g. TwoBlockMeshFrames/out/fields.xdmf, for a second check by
// tests/output/check_xdmf.py (python3 + h5py).
#include <gtest/gtest.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include "rhizo/output/FieldWriter.h"

namespace fs = std::filesystem;
using rhizo::BlockFields;
using rhizo::CellType;
using rhizo::FieldArray;
using rhizo::FieldFrame;
using rhizo::FieldWriter;
using rhizo::Mesh;

namespace {

// --- a minimal XML reader: elements, attributes, text, the five entities ----

struct XmlNode {
  std::string tag;
  std::map<std::string, std::string> attributes;
  std::string text;  ///< concatenated character data, entities decoded
  std::vector<XmlNode> children;

  std::vector<const XmlNode*> all(const std::string& child_tag) const {
    std::vector<const XmlNode*> out;
    for (const auto& c : children)
      if (c.tag == child_tag) out.push_back(&c);
    return out;
  }
  const XmlNode& one(const std::string& child_tag) const {
    const auto v = all(child_tag);
    if (v.size() != 1) {
      throw std::runtime_error("<" + tag + "> has " + std::to_string(v.size()) + " <" + child_tag +
                               "> children, expected 1");
    }
    return *v.front();
  }
  std::string attr(const std::string& name) const {
    const auto it = attributes.find(name);
    if (it == attributes.end()) throw std::runtime_error("<" + tag + "> has no attribute " + name);
    return it->second;
  }
};

class XmlParser {
public:
  explicit XmlParser(std::string text) : s_(std::move(text)) {}

  XmlNode parse_document() {
    skip_misc();
    XmlNode root = parse_element();
    skip_misc();
    if (pos_ != s_.size()) fail("content after the root element");
    return root;
  }

private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("XML error at offset " + std::to_string(pos_) + ": " + what);
  }
  bool starts_with(const char* p) const { return s_.compare(pos_, std::char_traits<char>::length(p), p) == 0; }
  void skip_ws() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  void skip_past(const char* end) {
    const auto e = s_.find(end, pos_);
    if (e == std::string::npos) fail(std::string("missing ") + end);
    pos_ = e + std::char_traits<char>::length(end);
  }
  /// Prolog, comments and white space between elements.
  void skip_misc() {
    for (;;) {
      skip_ws();
      if (starts_with("<?")) skip_past("?>");
      else if (starts_with("<!--")) skip_past("-->");
      else if (starts_with("<!DOCTYPE")) skip_past(">");
      else return;
    }
  }
  std::string parse_name() {
    const std::size_t start = pos_;
    while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_' ||
                                s_[pos_] == ':' || s_[pos_] == '-' || s_[pos_] == '.'))
      ++pos_;
    if (pos_ == start) fail("expected a name");
    return s_.substr(start, pos_ - start);
  }
  std::string decode(const std::string& raw) const {
    std::string out;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (raw[i] == '<') fail("'<' in character data");
      if (raw[i] != '&') {
        out += raw[i];
        continue;
      }
      const auto semi = raw.find(';', i);
      if (semi == std::string::npos) fail("unterminated entity");
      const std::string ent = raw.substr(i + 1, semi - i - 1);
      if (ent == "amp") out += '&';
      else if (ent == "lt") out += '<';
      else if (ent == "gt") out += '>';
      else if (ent == "quot") out += '"';
      else if (ent == "apos") out += '\'';
      else fail("unknown entity &" + ent + ";");
      i = semi;
    }
    return out;
  }
  XmlNode parse_element() {
    if (!starts_with("<")) fail("expected '<'");
    ++pos_;
    XmlNode node;
    node.tag = parse_name();
    for (;;) {
      skip_ws();
      if (starts_with("/>")) {
        pos_ += 2;
        return node;
      }
      if (starts_with(">")) {
        ++pos_;
        break;
      }
      const std::string name = parse_name();
      skip_ws();
      if (!starts_with("=")) fail("expected '=' after attribute " + name);
      ++pos_;
      skip_ws();
      const char quote = pos_ < s_.size() ? s_[pos_] : '\0';
      if (quote != '"' && quote != '\'') fail("attribute value not quoted");
      const auto end = s_.find(quote, ++pos_);
      if (end == std::string::npos) fail("unterminated attribute value");
      if (!node.attributes.emplace(name, decode(s_.substr(pos_, end - pos_))).second) {
        fail("duplicate attribute " + name);
      }
      pos_ = end + 1;
    }
    for (;;) {
      if (pos_ >= s_.size()) fail("missing </" + node.tag + ">");
      if (starts_with("</")) {
        pos_ += 2;
        if (parse_name() != node.tag) fail("mismatched end tag for <" + node.tag + ">");
        skip_ws();
        if (!starts_with(">")) fail("expected '>'");
        ++pos_;
        return node;
      }
      if (starts_with("<!--")) {
        skip_past("-->");
      } else if (starts_with("<")) {
        node.children.push_back(parse_element());
      } else {
        const auto next = s_.find('<', pos_);
        if (next == std::string::npos) fail("missing </" + node.tag + ">");
        node.text += decode(s_.substr(pos_, next - pos_));
        pos_ = next;
      }
    }
  }

  std::string s_;
  std::size_t pos_ = 0;
};

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

std::vector<long long> parse_dims(const std::string& s) {
  std::istringstream in(s);
  std::vector<long long> d;
  for (long long v; in >> v;) d.push_back(v);
  return d;
}

// --- what a parsed fields.xdmf says ------------------------------------------

struct XAttribute {
  std::string name, type, center, path;
  std::vector<long long> dims;
};
struct XGrid {
  std::string name, topology;
  long long n_elements = 0;
  int nodes_per_element = 0;
  std::string connectivity_path, geometry_path;
  std::map<std::string, XAttribute> attributes;
};
struct XFrame {
  double time = 0.0;
  std::vector<XGrid> grids;
  const XGrid& grid(const std::string& name) const {
    for (const auto& g : grids)
      if (g.name == name) return g;
    throw std::runtime_error("no grid " + name);
  }
};

/// Resolves a DataItem: checks its format, that its dataset exists in the .h5
/// next to the .xdmf with the declared shape, and returns the dataset path.
std::string check_data_item(const XmlNode& item, const fs::path& dir, const std::string& number_type) {
  EXPECT_EQ(item.attr("Format"), "HDF");
  EXPECT_EQ(item.attr("NumberType"), number_type);
  EXPECT_EQ(item.attr("Precision"), number_type == "Int" ? "4" : "8");
  const std::string ref = trim(item.text);
  const auto colon = ref.find(':');
  if (colon == std::string::npos) throw std::runtime_error("DataItem without file:path: " + ref);
  EXPECT_EQ(ref.substr(0, colon), "fields.h5") << "relative path expected";
  const std::string path = ref.substr(colon + 1);
  const auto ds = rhizo::read_hdf5_dataset((dir / ref.substr(0, colon)).string(), path);
  if (!ds) {
    ADD_FAILURE() << "dataset " << path << " referenced by the XDMF is missing";
    return path;
  }
  EXPECT_EQ(ds->shape, parse_dims(item.attr("Dimensions"))) << path;
  return path;
}

/// Parses fields.xdmf, checks its structure and every reference, and returns
/// the frames it describes.
std::vector<XFrame> read_xdmf(const fs::path& dir, long long n_nodes) {
  const XmlNode root = XmlParser(read_file(dir / "fields.xdmf")).parse_document();
  EXPECT_EQ(root.tag, "Xdmf");
  EXPECT_EQ(root.attr("Version"), "2.0");
  const XmlNode& temporal = root.one("Domain").one("Grid");
  EXPECT_EQ(temporal.attr("GridType"), "Collection");
  EXPECT_EQ(temporal.attr("CollectionType"), "Temporal");
  std::vector<XFrame> frames;
  for (const XmlNode* spatial : temporal.all("Grid")) {
    EXPECT_EQ(spatial->attr("GridType"), "Collection");
    EXPECT_EQ(spatial->attr("CollectionType"), "Spatial");
    XFrame frame;
    frame.time = std::stod(spatial->one("Time").attr("Value"));
    for (const XmlNode* g : spatial->all("Grid")) {
      EXPECT_EQ(g->attr("GridType"), "Uniform");
      EXPECT_EQ(std::stod(g->one("Time").attr("Value")), frame.time);
      XGrid grid;
      grid.name = g->attr("Name");
      const XmlNode& topo = g->one("Topology");
      grid.topology = topo.attr("TopologyType");
      grid.n_elements = std::stoll(topo.attr("NumberOfElements"));
      grid.nodes_per_element = std::stoi(topo.attr("NodesPerElement"));
      const XmlNode& conn = topo.one("DataItem");
      EXPECT_EQ(parse_dims(conn.attr("Dimensions")),
                (std::vector<long long>{grid.n_elements, grid.nodes_per_element}));
      grid.connectivity_path = check_data_item(conn, dir, "Int");
      // An element block shares all mesh nodes; an interface grid
      // (Polyvertex) has one point per vertex.
      const bool points = grid.topology == "Polyvertex";
      const long long n_grid_nodes = points ? grid.n_elements : n_nodes;
      if (points) {
        EXPECT_EQ(grid.nodes_per_element, 1);
      }
      const XmlNode& geom = g->one("Geometry");
      EXPECT_EQ(geom.attr("GeometryType"), "XYZ");
      const XmlNode& xyz = geom.one("DataItem");
      EXPECT_EQ(parse_dims(xyz.attr("Dimensions")), (std::vector<long long>{n_grid_nodes, 3}));
      grid.geometry_path = check_data_item(xyz, dir, "Float");
      if (!points) {
        EXPECT_EQ(grid.geometry_path, "/mesh/coordinates");
      }
      for (const XmlNode* a : g->all("Attribute")) {
        XAttribute attr;
        attr.name = a->attr("Name");
        attr.type = a->attr("AttributeType");
        attr.center = a->attr("Center");
        const XmlNode& item = a->one("DataItem");
        attr.dims = parse_dims(item.attr("Dimensions"));
        attr.path = check_data_item(item, dir, "Float");
        const std::map<std::string, long long> n_comp = {{"Scalar", 1}, {"Vector", 3}, {"Tensor6", 6}, {"Tensor", 9}};
        EXPECT_TRUE(n_comp.count(attr.type)) << attr.type;
        EXPECT_EQ(attr.dims.size(), 2u);
        if (n_comp.count(attr.type) && attr.dims.size() == 2) {
          EXPECT_EQ(attr.dims[1], n_comp.at(attr.type));
        }
        if (attr.center == "Node") {
          EXPECT_EQ(attr.dims.at(0), n_grid_nodes) << attr.name;
        } else if (attr.center == "Cell") {
          EXPECT_EQ(attr.dims.at(0), grid.n_elements) << attr.name;
        } else {
          ADD_FAILURE() << "Center " << attr.center;
        }
        EXPECT_TRUE(grid.attributes.emplace(attr.name, attr).second) << "duplicate attribute " << attr.name;
      }
      frame.grids.push_back(grid);
    }
    frames.push_back(frame);
  }
  return frames;
}

std::vector<double> h5_values(const fs::path& dir, const std::string& path) {
  const auto ds = rhizo::read_hdf5_dataset((dir / "fields.h5").string(), path);
  if (!ds) throw std::runtime_error("missing dataset " + path);
  return ds->values;
}

std::vector<long long> h5_shape(const fs::path& dir, const std::string& path) {
  const auto ds = rhizo::read_hdf5_dataset((dir / "fields.h5").string(), path);
  return ds ? ds->shape : std::vector<long long>{};
}

/// A field whose value identifies frame, item and component.
FieldArray make_field(const std::string& name, int n_comp, int n_items, int frame) {
  FieldArray f;
  f.name = name;
  f.n_components = n_comp;
  for (int i = 0; i < n_items; ++i)
    for (int c = 0; c < n_comp; ++c) f.values.push_back(1000.0 * frame + 10.0 * i + c + 0.5);
  return f;
}

/// 2-D mesh with two blocks of different cell types:
///   soil: two quads over (0..2) x (0..1); "root zone": two triangles above.
Mesh two_block_mesh() {
  Mesh m;
  m.dim = 2;
  m.nodes = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}, {1.5, 2, 0}};
  m.blocks.push_back({"soil", CellType::quad4, {0, 1, 4, 3, 1, 2, 5, 4}});
  m.blocks.push_back({"root zone", CellType::tri3, {3, 4, 6, 4, 5, 6}});
  return m;
}

FieldFrame two_block_frame(int k, double time) {
  FieldFrame f;
  f.time = time;
  f.step = 10 * (k + 1);
  f.nodal = {make_field("displacement", 3, 7, k), make_field("suction", 1, 7, k),
             make_field("gap_slip", 2, 7, k)};
  f.blocks = {BlockFields{"soil",
                          {make_field("cauchy_stress", 6, 2, k), make_field("deformation_gradient", 9, 2, k),
                           make_field("plastic_strain", 1, 2, k)}},
              BlockFields{"root zone", {make_field("cauchy_stress", 6, 2, k)}}};
  return f;
}

class FieldWriterTest : public ::testing::Test {
protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    if (const char* keep = std::getenv("RHIZO_OUTPUT_TEST_DIR")) {
      dir_ = fs::path(keep) / info->name();
      keep_ = true;
    } else {
      dir_ = fs::temp_directory_path() /
             ("rhizo_test_fields_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    }
    fs::remove_all(dir_);
  }
  void TearDown() override {
    if (!keep_) fs::remove_all(dir_);
  }
  fs::path dir_;
  bool keep_ = false;
};

}  // namespace

TEST_F(FieldWriterTest, TwoBlockMeshFrames) {
  const Mesh mesh = two_block_mesh();
  const std::vector<double> times = {0.25, 1.0 / 3.0};
  {
    FieldWriter w((dir_ / "out").string(), mesh);  // the directory is created
    EXPECT_EQ(w.h5_path(), (dir_ / "out" / "fields.h5").string());
    EXPECT_EQ(w.xdmf_path(), (dir_ / "out" / "fields.xdmf").string());
    for (int k = 0; k < 2; ++k) {
      w.write(two_block_frame(k, times[k]));
      // Consistent after every frame, while the writer still holds the file.
      EXPECT_EQ(read_xdmf(dir_ / "out", 7).size(), static_cast<std::size_t>(k + 1));
    }
  }
  const fs::path out = dir_ / "out";
  EXPECT_FALSE(fs::exists(out / "fields.xdmf.tmp"));
  const auto frames = read_xdmf(out, 7);
  ASSERT_EQ(frames.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    const XFrame& f = frames[k];
    EXPECT_EQ(f.time, times[k]);  // written with full precision
    ASSERT_EQ(f.grids.size(), 2u);
    EXPECT_EQ(f.grids[0].name, "soil");
    EXPECT_EQ(f.grids[1].name, "root zone");

    const XGrid& soil = f.grid("soil");
    EXPECT_EQ(soil.topology, "Quadrilateral");
    EXPECT_EQ(soil.n_elements, 2);
    EXPECT_EQ(soil.nodes_per_element, 4);
    EXPECT_EQ(soil.connectivity_path, "/mesh/soil/connectivity");
    const XGrid& root = f.grid("root zone");
    EXPECT_EQ(root.topology, "Triangle");
    EXPECT_EQ(root.nodes_per_element, 3);
    EXPECT_EQ(root.connectivity_path, "/mesh/root_zone/connectivity");

    const std::string fp = "/frames/" + std::to_string(k);
    struct Expected {
      const char* name;
      const char* type;
      const char* center;
      std::string path;
    };
    const std::vector<Expected> nodal = {{"displacement", "Vector", "Node", fp + "/nodal/displacement"},
                                         {"suction", "Scalar", "Node", fp + "/nodal/suction"},
                                         {"gap_slip_0", "Scalar", "Node", fp + "/nodal/gap_slip_0"},
                                         {"gap_slip_1", "Scalar", "Node", fp + "/nodal/gap_slip_1"}};
    for (const XGrid* g : {&soil, &root}) {
      for (const auto& e : nodal) {
        ASSERT_TRUE(g->attributes.count(e.name)) << g->name << " lacks " << e.name;
        const XAttribute& a = g->attributes.at(e.name);
        EXPECT_EQ(a.type, e.type);
        EXPECT_EQ(a.center, e.center);
        EXPECT_EQ(a.path, e.path);
      }
    }
    EXPECT_EQ(soil.attributes.size(), 7u);
    EXPECT_EQ(soil.attributes.at("cauchy_stress").type, "Tensor6");
    EXPECT_EQ(soil.attributes.at("cauchy_stress").center, "Cell");
    EXPECT_EQ(soil.attributes.at("cauchy_stress").path, fp + "/soil/cauchy_stress");
    EXPECT_EQ(soil.attributes.at("deformation_gradient").type, "Tensor");
    EXPECT_EQ(soil.attributes.at("plastic_strain").type, "Scalar");
    EXPECT_EQ(root.attributes.size(), 5u);
    EXPECT_EQ(root.attributes.at("cauchy_stress").path, fp + "/root_zone/cauchy_stress");
  }

  // The stored values.
  std::vector<double> xyz;
  for (const auto& x : mesh.nodes) xyz.insert(xyz.end(), {x[0], x[1], x[2]});
  EXPECT_EQ(h5_values(out, "/mesh/coordinates"), xyz);
  EXPECT_EQ(h5_values(out, "/mesh/soil/connectivity"), (std::vector<double>{0, 1, 4, 3, 1, 2, 5, 4}));
  EXPECT_EQ(h5_values(out, "/mesh/root_zone/connectivity"), (std::vector<double>{3, 4, 6, 4, 5, 6}));
  for (int k = 0; k < 2; ++k) {
    const FieldFrame given = two_block_frame(k, times[k]);
    const std::string fp = "/frames/" + std::to_string(k);
    EXPECT_EQ(h5_values(out, fp + "/nodal/displacement"), given.nodal[0].values);
    EXPECT_EQ(h5_shape(out, fp + "/nodal/suction"), (std::vector<long long>{7, 1}));
    EXPECT_EQ(h5_values(out, fp + "/nodal/suction"), given.nodal[1].values);
    for (int c = 0; c < 2; ++c) {
      const auto split = h5_values(out, fp + "/nodal/gap_slip_" + std::to_string(c));
      ASSERT_EQ(split.size(), 7u);
      for (int i = 0; i < 7; ++i) EXPECT_EQ(split[i], given.nodal[2].values[2 * i + c]);
    }
    // Tensor6: given xx yy zz xy yz xz, stored xx xy xz yy yz zz.
    const auto& voigt = given.blocks[0].cell[0].values;
    const auto stored = h5_values(out, fp + "/soil/cauchy_stress");
    ASSERT_EQ(stored.size(), 12u);
    const int order[6] = {0, 3, 5, 1, 4, 2};
    for (int e = 0; e < 2; ++e)
      for (int j = 0; j < 6; ++j) EXPECT_EQ(stored[6 * e + j], voigt[6 * e + order[j]]);
    EXPECT_EQ(h5_values(out, fp + "/soil/deformation_gradient"), given.blocks[0].cell[1].values);
    EXPECT_EQ(h5_values(out, fp + "/soil/plastic_strain"), given.blocks[0].cell[2].values);
  }
}

TEST_F(FieldWriterTest, XdmfIsReadableBeforeTheFirstFrame) {
  FieldWriter w(dir_.string(), two_block_mesh());
  EXPECT_TRUE(read_xdmf(dir_, 7).empty());
  EXPECT_EQ(h5_shape(dir_, "/mesh/coordinates"), (std::vector<long long>{7, 3}));
}

TEST_F(FieldWriterTest, ThreeDimensionalCellsAndPolylines) {
  Mesh m;
  m.dim = 3;
  // Unit cube (nodes 0-7), a tetrahedron on its top (node 8), a root line.
  m.nodes = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1},
             {1, 1, 1}, {0, 1, 1}, {0.5, 0.5, 2}, {0.5, 0.5, 3}};
  m.blocks.push_back({"soil", CellType::hex8, {0, 1, 2, 3, 4, 5, 6, 7}});
  m.blocks.push_back({"cap", CellType::tet4, {4, 5, 6, 8}});
  m.blocks.push_back({"root", CellType::line2, {8, 9}});
  {
    FieldWriter w(dir_.string(), m);
    FieldFrame f;
    f.time = 2.0;
    f.nodal = {make_field("displacement", 3, 10, 0)};
    f.blocks = {BlockFields{"root", {make_field("axial_force", 1, 1, 0)}}};
    w.write(f);
  }
  const auto frames = read_xdmf(dir_, 10);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].grid("soil").topology, "Hexahedron");
  EXPECT_EQ(frames[0].grid("soil").nodes_per_element, 8);
  EXPECT_EQ(frames[0].grid("cap").topology, "Tetrahedron");
  EXPECT_EQ(frames[0].grid("cap").nodes_per_element, 4);
  EXPECT_EQ(frames[0].grid("root").topology, "Polyline");
  EXPECT_EQ(frames[0].grid("root").nodes_per_element, 2);
  EXPECT_EQ(frames[0].grid("root").attributes.at("axial_force").center, "Cell");
  EXPECT_EQ(frames[0].grid("cap").attributes.count("axial_force"), 0u);
  EXPECT_EQ(h5_values(dir_, "/mesh/root/connectivity"), (std::vector<double>{8, 9}));
}

TEST_F(FieldWriterTest, BlockNamesAreMadeSafeAndEmptyBlocksLeftOut) {
  Mesh m = two_block_mesh();
  m.blocks[0].name = "nodal";        // would clash with /frames/<k>/nodal
  m.blocks[1].name = "a/b <&>";      // not an HDF5 link name
  m.blocks.push_back({"coordinates", CellType::quad4, {}});  // reserved, and empty
  {
    FieldWriter w(dir_.string(), m);
    FieldFrame f;
    f.nodal = {make_field("u", 3, 7, 0)};
    f.blocks = {BlockFields{"nodal", {make_field("p", 1, 2, 0)}},
                BlockFields{"a/b <&>", {make_field("p", 1, 2, 0)}}};
    w.write(f);
  }
  EXPECT_EQ(h5_shape(dir_, "/mesh/nodal_block/connectivity"), (std::vector<long long>{2, 4}));
  EXPECT_EQ(h5_shape(dir_, "/mesh/a_b____/connectivity"), (std::vector<long long>{2, 3}));
  EXPECT_EQ(h5_shape(dir_, "/mesh/coordinates_block/connectivity"), (std::vector<long long>{0, 4}));
  EXPECT_EQ(h5_shape(dir_, "/frames/0/nodal_block/p"), (std::vector<long long>{2, 1}));
  EXPECT_EQ(h5_shape(dir_, "/frames/0/nodal/u"), (std::vector<long long>{7, 3}));
  const auto frames = read_xdmf(dir_, 7);
  ASSERT_EQ(frames.size(), 1u);
  ASSERT_EQ(frames[0].grids.size(), 2u);  // the empty block is not in the XDMF
  EXPECT_EQ(frames[0].grids[0].name, "nodal");
  EXPECT_EQ(frames[0].grids[1].name, "a/b <&>");  // escaped in the XML, intact when read
  EXPECT_EQ(frames[0].grids[1].attributes.at("p").path, "/frames/0/a_b____/p");
}

TEST_F(FieldWriterTest, BadFramesThrowAndWriteNothing) {
  FieldWriter w(dir_.string(), two_block_mesh());
  const auto expect_error = [&](FieldFrame f, const std::string& message) {
    try {
      w.write(f);
      ADD_FAILURE() << "expected std::invalid_argument containing: " << message;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  FieldFrame f = two_block_frame(0, 1.0);
  f.nodal[0].values.pop_back();
  expect_error(f, "nodal field 'displacement' has 20 values, expected 7 x 3 = 21");

  f = two_block_frame(0, 1.0);
  f.blocks[1].cell[0].values.push_back(1.0);
  expect_error(f, "block 'root zone' cell field 'cauchy_stress' has 13 values, expected 2 x 6 = 12");

  f = two_block_frame(0, 1.0);
  f.blocks[0].block = "sol";
  expect_error(f, "unknown block 'sol' (the mesh has 'soil', 'root zone')");

  f = two_block_frame(0, 1.0);
  f.blocks.push_back(f.blocks[1]);
  expect_error(f, "block 'root zone' given twice");

  f = two_block_frame(0, 1.0);
  f.nodal.push_back(f.nodal[1]);
  expect_error(f, "field 'suction' (dataset nodal/suction) is given twice");

  f = two_block_frame(0, 1.0);
  f.nodal[1].n_components = 0;
  expect_error(f, "has n_components = 0");

  // Nothing of those reached the files; the next good frame is frame 0.
  EXPECT_TRUE(read_xdmf(dir_, 7).empty());
  EXPECT_TRUE(h5_shape(dir_, "/frames/0/nodal/displacement").empty());
  w.write(two_block_frame(0, 1.0));
  EXPECT_EQ(read_xdmf(dir_, 7).size(), 1u);
  EXPECT_EQ(h5_shape(dir_, "/frames/0/nodal/displacement"), (std::vector<long long>{7, 3}));
}

TEST_F(FieldWriterTest, BadMeshesThrow) {
  Mesh m = two_block_mesh();
  m.blocks[1].connectivity[5] = 7;  // only nodes 0..6 exist
  try {
    FieldWriter w(dir_.string(), m);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("block 'root zone' element 1 refers to node 7, outside [0, 7)"),
              std::string::npos)
        << e.what();
  }
  m = two_block_mesh();
  m.blocks[0].connectivity.pop_back();
  EXPECT_THROW(FieldWriter(dir_.string(), m), std::invalid_argument);
  m = two_block_mesh();
  m.blocks[1].name = "soil";
  EXPECT_THROW(FieldWriter(dir_.string(), m), std::invalid_argument);
}

TEST_F(FieldWriterTest, UnwritableDirectoryNamesThePath) {
  fs::create_directories(dir_);
  std::ofstream(dir_ / "a_file") << "x";
  try {
    FieldWriter w((dir_ / "a_file" / "out").string(), two_block_mesh());
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("a_file"), std::string::npos) << e.what();
  }
}

/// Point fields of an interface as RunOutput writes them (2-D: one tangential
/// component), values identifying the frame; status 0 open, 1 stick, 2 slip.
rhizo::InterfaceFields interface_frame_fields(const std::string& name, int n_points, int k) {
  FieldArray status{"status", 1, {}};
  for (int i = 0; i < n_points; ++i) status.values.push_back((i + k) % 3);
  return {name,
          {make_field("displacement", 3, n_points, k), make_field("gap", 1, n_points, k),
           make_field("normal_traction", 1, n_points, k), make_field("tangential_traction", 1, n_points, k),
           make_field("slip", 1, n_points, k), status}};
}

TEST_F(FieldWriterTest, InterfacePointGrids) {
  const Mesh mesh = two_block_mesh();
  // "root/soil": the points on nodes 5, 3, 4 (point order is the interface's,
  // not the mesh's); "empty": no points, stored but left out of the XDMF.
  const std::vector<rhizo::InterfacePoints> interfaces = {{"root/soil", {5, 3, 4}}, {"empty", {}}};
  const std::vector<double> times = {0.0, 0.5};
  {
    FieldWriter w((dir_ / "out").string(), mesh, interfaces);
    for (int k = 0; k < 2; ++k) {
      FieldFrame f = two_block_frame(k, times[k]);
      f.interfaces = {interface_frame_fields("root/soil", 3, k), rhizo::InterfaceFields{"empty", {}}};
      w.write(f);
    }
  }
  const fs::path out = dir_ / "out";
  EXPECT_EQ(h5_values(out, "/interfaces/root_soil/coordinates"), (std::vector<double>{2, 1, 0, 0, 1, 0, 1, 1, 0}));
  EXPECT_EQ(h5_values(out, "/interfaces/root_soil/slave_nodes"), (std::vector<double>{5, 3, 4}));
  EXPECT_EQ(h5_values(out, "/interfaces/root_soil/vertices"), (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(h5_shape(out, "/interfaces/empty/coordinates"), (std::vector<long long>{0, 3}));

  const auto frames = read_xdmf(out, 7);
  ASSERT_EQ(frames.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    const XFrame& f = frames[k];
    ASSERT_EQ(f.grids.size(), 3u);  // soil, root zone, interface_root/soil
    const XGrid& g = f.grid("interface_root/soil");
    EXPECT_EQ(g.topology, "Polyvertex");
    EXPECT_EQ(g.n_elements, 3);
    EXPECT_EQ(g.connectivity_path, "/interfaces/root_soil/vertices");
    EXPECT_EQ(g.geometry_path, "/interfaces/root_soil/coordinates");
    EXPECT_EQ(g.attributes.size(), 6u);  // only its own point data, no mesh nodal fields
    const std::string fp = "/frames/" + std::to_string(k) + "/interfaces/root_soil/";
    const rhizo::InterfaceFields given = interface_frame_fields("root/soil", 3, k);
    for (const FieldArray& a : given.point) {
      ASSERT_TRUE(g.attributes.count(a.name)) << a.name;
      EXPECT_EQ(g.attributes.at(a.name).center, "Node");
      EXPECT_EQ(g.attributes.at(a.name).type, a.n_components == 3 ? "Vector" : "Scalar");
      EXPECT_EQ(g.attributes.at(a.name).path, fp + a.name);
      EXPECT_EQ(h5_values(out, fp + a.name), a.values);
    }
    EXPECT_EQ(f.grid("soil").attributes.count("gap"), 0u);
  }
}

TEST_F(FieldWriterTest, BadInterfacesThrow) {
  const Mesh mesh = two_block_mesh();
  try {
    FieldWriter w(dir_.string(), mesh, {{"contact", {0, 7}}});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("interface 'contact' point 1 is node 7, outside [0, 7)"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(FieldWriter(dir_.string(), mesh, {{"contact", {0}}, {"contact", {1}}}), std::invalid_argument);

  FieldWriter w(dir_.string(), mesh, {{"contact", {3, 4}}});
  const auto expect_error = [&](FieldFrame f, const std::string& message) {
    try {
      w.write(f);
      ADD_FAILURE() << "expected std::invalid_argument containing: " << message;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  FieldFrame f = two_block_frame(0, 1.0);
  f.interfaces = {interface_frame_fields("contakt", 2, 0)};
  expect_error(f, "unknown interface 'contakt' (the writer has 'contact')");
  f.interfaces = {interface_frame_fields("contact", 3, 0)};
  expect_error(f, "interface 'contact' point field 'displacement' has 9 values, expected 2 x 3 = 6");
  f.interfaces = {interface_frame_fields("contact", 2, 0), interface_frame_fields("contact", 2, 0)};
  expect_error(f, "interface 'contact' given twice");
  EXPECT_TRUE(read_xdmf(dir_, 7).empty());
}

TEST(OutputHdf5Read, MissingFileOrDatasetIsNullopt) {
  EXPECT_FALSE(rhizo::read_hdf5_dataset("/nonexistent/fields.h5", "/mesh/coordinates"));
  const fs::path not_h5 = fs::temp_directory_path() / ("rhizo_not_h5_" + std::to_string(::getpid()));
  std::ofstream(not_h5) << "not an HDF5 file";
  EXPECT_FALSE(rhizo::read_hdf5_dataset(not_h5.string(), "/mesh/coordinates"));
  fs::remove(not_h5);
}
