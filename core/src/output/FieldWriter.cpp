// fields.h5 + fields.xdmf; the layout is described in FieldWriter.h.
//
// XDMF structure (Version 2.0, what ParaView's "Xdmf Reader" reads):
//   Domain / Grid "fields" (Collection, Temporal)
//     Grid "frame_<k>" (Collection, Spatial) + Time    one per written frame
//       Grid "<block>" (Uniform) + Time                one per element block
//         Topology  -> fields.h5:/mesh/<block>/connectivity
//         Geometry  -> fields.h5:/mesh/coordinates (XYZ, all nodes)
//         Attribute Center="Node" -> fields.h5:/frames/<k>/nodal/<name>
//         Attribute Center="Cell" -> fields.h5:/frames/<k>/<block>/<name>
//       Grid "interface_<name>" (Uniform) + Time      one per contact interface
//         Topology Polyvertex -> fields.h5:/interfaces/<i>/vertices
//         Geometry  -> fields.h5:/interfaces/<i>/coordinates (its points only)
//         Attribute Center="Node" -> fields.h5:/frames/<k>/interfaces/<i>/<name>
// One grid per block is needed because a uniform grid holds one cell type.
// An interface grid has its own points (the slave nodes), so its point data
// (e.g. its "displacement" for Warp By Vector) is given per point, not per
// mesh node.
// Every block grid shares all nodes; ParaView draws only those its cells use.
// Since the topology and geometry paths are the same in every frame, the
// reader caches them and reads only the attributes when the time changes.
// Node order within a cell is that of Gmsh and VTK, which XDMF shares.
//
// Crash safety: the .h5 is flushed after each frame, and the .xdmf is written
// to a temporary file and renamed over the old one, so a reader never sees a
// half-written .xdmf and the pair on disk always describes complete frames.
// The writer does not take HDF5's file lock, so the files can be opened (by
// ParaView or h5py) while a run is going.
#include "rhizo/output/FieldWriter.h"

#include <hdf5.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <cstdlib>
#include <system_error>

namespace rhizo {

namespace {

constexpr const char* kH5FileName = "fields.h5";
constexpr const char* kXdmfFileName = "fields.xdmf";

struct CellInfo {
  const char* name;           ///< rhizo name, stored as the block's "cell_type"
  const char* xdmf_topology;  ///< XDMF TopologyType
  int n_nodes;
};

CellInfo cell_info(CellType t) {
  switch (t) {
    case CellType::tri3: return {"tri3", "Triangle", 3};
    case CellType::quad4: return {"quad4", "Quadrilateral", 4};
    case CellType::tet4: return {"tet4", "Tetrahedron", 4};
    case CellType::hex8: return {"hex8", "Hexahedron", 8};
    case CellType::line2: return {"line2", "Polyline", 2};
  }
  throw std::invalid_argument("FieldWriter: unknown cell type " + std::to_string(static_cast<int>(t)));
}

/// Symmetric tensor: FieldArray order xx yy zz xy yz xz -> XDMF Tensor6 order
/// xx xy xz yy yz zz (the order vtkXdmfReader expands into a 3x3 tensor).
constexpr int kTensor6FromVoigt[6] = {0, 3, 5, 1, 4, 2};
constexpr const char* kTensor6Components = "xx xy xz yy yz zz";

/// Owns an HDF5 identifier and closes it with the matching H5?close.
class Handle {
public:
  using Closer = herr_t (*)(hid_t);
  Handle(hid_t id, Closer close) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void close() { reset(-1); }
  void reset(hid_t id) {
    if (id_ >= 0) close_(id_);
    id_ = id;
  }

private:
  hid_t id_;
  Closer close_;
};

/// Turns off HDF5's printing of its error stack for the lifetime of the
/// object (errors are reported as exceptions instead) and restores it after.
class QuietHdf5Errors {
public:
  QuietHdf5Errors() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5Errors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietHdf5Errors(const QuietHdf5Errors&) = delete;
  QuietHdf5Errors& operator=(const QuietHdf5Errors&) = delete;

private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

/// File-access properties without file locking (see the top of this file).
hid_t file_access_without_locking() {
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
#if H5_VERSION_GE(1, 10, 7)
  if (fapl >= 0) H5Pset_file_locking(fapl, false, true);
#endif
  return fapl;
}

std::string format_double(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip
  return std::string(buf, res.ptr);
}

std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

/// A name usable both as an HDF5 link name and inside an XDMF "file:/path"
/// reference: [A-Za-z0-9_.-], other characters replaced by '_'.
std::string sanitize(const std::string& name) {
  std::string out = name.empty() ? std::string("_") : name;
  for (char& c : out) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '.' || c == '-';
    if (!ok) c = '_';
  }
  if (out == "." || out == "..") out = "_" + out;
  return out;
}

// --- small HDF5 writers; each throws std::runtime_error naming `file` ---------

[[noreturn]] void hdf5_failure(const std::string& file, const std::string& what) {
  throw std::runtime_error(file + ": cannot " + what);
}

hid_t create_group(hid_t parent, const std::string& name, const std::string& file,
                   const std::string& where) {
  const hid_t g = H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) hdf5_failure(file, "create group " + where);
  return g;
}

void write_dataset(hid_t parent, const std::string& name, hid_t file_type, hid_t mem_type,
                   const void* data, hsize_t rows, hsize_t cols, const std::string& file,
                   const std::string& where) {
  const hsize_t dims[2] = {rows, cols};
  Handle space(H5Screate_simple(2, dims, nullptr), H5Sclose);
  if (!space.valid()) hdf5_failure(file, "create dataspace for " + where);
  Handle dset(H5Dcreate2(parent, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                         H5P_DEFAULT),
              H5Dclose);
  if (!dset.valid()) hdf5_failure(file, "create dataset " + where);
  if (rows * cols > 0 && H5Dwrite(dset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
    hdf5_failure(file, "write dataset " + where);
  }
}

void write_attribute(hid_t obj, const char* name, hid_t file_type, hid_t mem_type, const void* value,
                     const std::string& file, const std::string& where) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(obj, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!space.valid() || !attr.valid() || H5Awrite(attr.get(), mem_type, value) < 0) {
    hdf5_failure(file, std::string("write attribute '") + name + "' of " + where);
  }
}

void write_attribute(hid_t obj, const char* name, double v, const std::string& file,
                     const std::string& where) {
  write_attribute(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &v, file, where);
}

void write_attribute(hid_t obj, const char* name, int v, const std::string& file,
                     const std::string& where) {
  write_attribute(obj, name, H5T_STD_I32LE, H5T_NATIVE_INT, &v, file, where);
}

/// A variable-length UTF-8 string attribute (h5py reads it as str).
void write_attribute(hid_t obj, const char* name, const std::string& v, const std::string& file,
                     const std::string& where) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  if (!type.valid() || H5Tset_size(type.get(), H5T_VARIABLE) < 0 ||
      H5Tset_cset(type.get(), H5T_CSET_UTF8) < 0) {
    hdf5_failure(file, "create string type for " + where);
  }
  const char* data = v.c_str();
  write_attribute(obj, name, type.get(), type.get(), &data, file, where);
}

/// An XDMF attribute of one frame, as written to the .xdmf.
struct AttributeRecord {
  std::string name;            ///< display name (the FieldArray name, or name_i)
  const char* type;            ///< Scalar | Vector | Tensor6 | Tensor
  long long n_rows;
  int n_columns;
  std::string h5_path;         ///< e.g. /frames/3/nodal/displacement
};

struct FrameRecord {
  double time = 0.0;
  int step = 0;
  int index = 0;
  std::vector<AttributeRecord> nodal;
  std::vector<std::vector<AttributeRecord>> cell;   ///< per mesh block
  std::vector<std::vector<AttributeRecord>> point;  ///< per contact interface
};

/// A dataset of a frame, validated and laid out, ready to be written.
struct PlannedDataset {
  std::string group;         ///< path under /frames/<k>: "nodal", a block group or "interfaces/<i>"
  std::string link;          ///< dataset name in that group
  int block = -1;            ///< the block (cell data) or
  int interface = -1;        ///< the interface (point data) it belongs to
  AttributeRecord record;    ///< without h5_path yet
  bool tensor6 = false;
  const double* data = nullptr;  ///< points into the frame, or into `owned`
  std::vector<double> owned;
};

void plan_field(const FieldArray& f, long long n_rows, const std::string& group,
                const std::string& where, std::vector<PlannedDataset>& out) {
  const int c = f.n_components;
  if (c < 1) {
    throw std::invalid_argument("FieldWriter: " + where + " field '" + f.name + "' has n_components = " +
                                std::to_string(c) + ", expected at least 1");
  }
  const auto expected = static_cast<std::size_t>(n_rows) * static_cast<std::size_t>(c);
  if (f.values.size() != expected) {
    throw std::invalid_argument("FieldWriter: " + where + " field '" + f.name + "' has " +
                                std::to_string(f.values.size()) + " values, expected " +
                                std::to_string(n_rows) + " x " + std::to_string(c) + " = " +
                                std::to_string(expected));
  }
  const std::string link = sanitize(f.name);
  if (c == 1 || c == 3 || c == 6 || c == 9) {
    PlannedDataset d;
    d.group = group;
    d.link = link;
    d.record.name = f.name;
    d.record.type = c == 1 ? "Scalar" : c == 3 ? "Vector" : c == 6 ? "Tensor6" : "Tensor";
    d.record.n_rows = n_rows;
    d.record.n_columns = c;
    if (c == 6) {
      d.tensor6 = true;
      d.owned.resize(f.values.size());
      for (long long i = 0; i < n_rows; ++i) {
        for (int j = 0; j < 6; ++j) d.owned[6 * i + j] = f.values[6 * i + kTensor6FromVoigt[j]];
      }
      d.data = d.owned.data();
    } else {
      d.data = f.values.data();
    }
    out.push_back(std::move(d));
    return;
  }
  for (int j = 0; j < c; ++j) {
    PlannedDataset d;
    d.group = group;
    d.link = link + "_" + std::to_string(j);
    d.record.name = f.name + "_" + std::to_string(j);
    d.record.type = "Scalar";
    d.record.n_rows = n_rows;
    d.record.n_columns = 1;
    d.owned.resize(static_cast<std::size_t>(n_rows));
    for (long long i = 0; i < n_rows; ++i) d.owned[i] = f.values[c * i + j];
    d.data = d.owned.data();
    out.push_back(std::move(d));
  }
}

void write_data_item(std::ostream& x, const std::string& indent, long long rows, int cols,
                     bool integer, const std::string& h5_path) {
  x << indent << "<DataItem Dimensions=\"" << rows << ' ' << cols << "\" NumberType=\""
    << (integer ? "Int\" Precision=\"4" : "Float\" Precision=\"8") << "\" Format=\"HDF\">"
    << kH5FileName << ':' << xml_escape(h5_path) << "</DataItem>\n";
}

void write_xdmf_attribute(std::ostream& x, const AttributeRecord& a, const char* center) {
  x << "          <Attribute Name=\"" << xml_escape(a.name) << "\" AttributeType=\"" << a.type
    << "\" Center=\"" << center << "\">\n";
  write_data_item(x, "            ", a.n_rows, a.n_columns, false, a.h5_path);
  x << "          </Attribute>\n";
}

}  // namespace

struct FieldWriter::Impl {
  struct Block {
    std::string name;   ///< mesh name
    std::string group;  ///< HDF5 group name (sanitized, unique)
    CellInfo cell;
    long long n_elements = 0;
  };
  struct Interface {
    std::string name;   ///< interface name
    std::string group;  ///< HDF5 group name under /interfaces (sanitized, unique)
    std::vector<int> nodes;
    long long n_points = 0;
  };

  std::filesystem::path directory;
  std::string h5_path;
  std::string xdmf_path;
  hid_t file = -1;
  long long n_nodes = 0;
  std::vector<Block> blocks;
  std::map<std::string, int> block_index;  ///< mesh name -> index in blocks
  std::vector<Interface> interfaces;
  std::map<std::string, int> interface_index;  ///< interface name -> index in interfaces
  std::vector<FrameRecord> frames;
  int next_frame = 0;  ///< a frame that failed half-way leaves its index unused

  /// Validates the mesh and interfaces, names the groups, creates the directory.
  void setup(const std::string& dir, const Mesh& mesh, const std::vector<InterfacePoints>& interfaces);
  void write_mesh(const Mesh& mesh);
  void write_interfaces(const Mesh& mesh);
  void write_xdmf() const;
  /// Runs `fill` on the newly opened file, flushes it and writes the .xdmf;
  /// on any error closes the file and rethrows.
  template <class Fill>
  void finish_opening(Fill fill) {
    try {
      fill();
      if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0) hdf5_failure(h5_path, "flush");
      write_xdmf();
    } catch (...) {
      H5Fclose(file);
      file = -1;
      throw;
    }
  }
};

void FieldWriter::Impl::setup(const std::string& dir, const Mesh& mesh, const std::vector<InterfacePoints>& interfaces) {
  Impl& m = *this;
  m.directory = dir;
  m.h5_path = (m.directory / kH5FileName).string();
  m.xdmf_path = (m.directory / kXdmfFileName).string();

  // Validate the mesh before touching the disk.
  m.n_nodes = static_cast<long long>(mesh.nodes.size());
  std::set<std::string> used_groups = {"coordinates", "nodal", "interfaces"};  // reserved link names
  for (const ElementBlock& b : mesh.blocks) {
    Impl::Block blk;
    blk.name = b.name;
    blk.cell = cell_info(b.type);
    if (m.block_index.count(b.name)) {
      throw std::invalid_argument("FieldWriter: two element blocks are named '" + b.name + "'");
    }
    if (b.connectivity.size() % blk.cell.n_nodes != 0) {
      throw std::invalid_argument("FieldWriter: block '" + b.name + "' has " +
                                  std::to_string(b.connectivity.size()) +
                                  " connectivity entries, not a multiple of " +
                                  std::to_string(blk.cell.n_nodes) + " (" + blk.cell.name + ")");
    }
    for (std::size_t i = 0; i < b.connectivity.size(); ++i) {
      if (b.connectivity[i] < 0 || b.connectivity[i] >= m.n_nodes) {
        throw std::invalid_argument("FieldWriter: block '" + b.name + "' element " +
                                    std::to_string(i / blk.cell.n_nodes) + " refers to node " +
                                    std::to_string(b.connectivity[i]) + ", outside [0, " +
                                    std::to_string(m.n_nodes) + ")");
      }
    }
    blk.n_elements = static_cast<long long>(b.connectivity.size()) / blk.cell.n_nodes;
    std::string group = sanitize(b.name);
    if (used_groups.count(group)) {
      const std::string base = group + "_block";
      group = base;
      for (int k = 2; used_groups.count(group); ++k) group = base + "_" + std::to_string(k);
    }
    used_groups.insert(group);
    blk.group = group;
    m.block_index[b.name] = static_cast<int>(m.blocks.size());
    m.blocks.push_back(std::move(blk));
  }
  std::set<std::string> used_interface_groups;
  for (const InterfacePoints& ip : interfaces) {
    if (m.interface_index.count(ip.name)) {
      throw std::invalid_argument("FieldWriter: two contact interfaces are named '" + ip.name + "'");
    }
    for (std::size_t i = 0; i < ip.nodes.size(); ++i) {
      if (ip.nodes[i] < 0 || ip.nodes[i] >= m.n_nodes) {
        throw std::invalid_argument("FieldWriter: interface '" + ip.name + "' point " + std::to_string(i) +
                                    " is node " + std::to_string(ip.nodes[i]) + ", outside [0, " +
                                    std::to_string(m.n_nodes) + ")");
      }
    }
    Impl::Interface ifc;
    ifc.name = ip.name;
    ifc.nodes = ip.nodes;
    ifc.n_points = static_cast<long long>(ip.nodes.size());
    std::string group = sanitize(ip.name);
    for (int k = 2; used_interface_groups.count(group); ++k) group = sanitize(ip.name) + "_" + std::to_string(k);
    used_interface_groups.insert(group);
    ifc.group = group;
    m.interface_index[ip.name] = static_cast<int>(m.interfaces.size());
    m.interfaces.push_back(std::move(ifc));
  }

  std::error_code ec;
  std::filesystem::create_directories(m.directory, ec);
  if (ec) {
    throw std::runtime_error("cannot create output directory '" + m.directory.string() + "': " +
                             ec.message());
  }
}

FieldWriter::FieldWriter(const std::string& directory, const Mesh& mesh,
                         const std::vector<InterfacePoints>& interfaces)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.setup(directory, mesh, interfaces);
  QuietHdf5Errors quiet;
  Handle fapl(file_access_without_locking(), H5Pclose);
  m.file = H5Fcreate(m.h5_path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get());
  if (m.file < 0) hdf5_failure(m.h5_path, "create the file (is the directory writable?)");
  m.finish_opening([&] {
    m.write_mesh(mesh);
    m.write_interfaces(mesh);
    Handle frames(create_group(m.file, "frames", m.h5_path, "/frames"), H5Gclose);
  });
}

namespace {

/// The XDMF attribute types, so that a record read back points to a literal.
const char* attribute_type(const std::string& t) {
  for (const char* known : {"Scalar", "Vector", "Tensor6", "Tensor"})
    if (t == known) return known;
  return nullptr;
}

void save_records(ArchiveWriter& ar, const std::string& what, const std::vector<AttributeRecord>& records) {
  ar.put(what, records.size());
  for (const AttributeRecord& a : records) {
    ar.put("name", a.name);
    ar.put("type", std::string(a.type));
    ar.put("rows", a.n_rows);
    ar.put("columns", a.n_columns);
    ar.put("dataset", a.h5_path);
  }
}

std::vector<AttributeRecord> load_records(ArchiveReader& ar, const std::string& what) {
  const std::size_t n = ar.get<std::size_t>(what);
  if (n > 100000) ar.fail("corrupt field-frame records");
  std::vector<AttributeRecord> records(n);
  for (AttributeRecord& a : records) {
    a.name = ar.get_string("name");
    const std::string type = ar.get_string("type");
    a.type = attribute_type(type);
    if (!a.type) ar.fail("unknown XDMF attribute type '" + type + "'");
    a.n_rows = ar.get<long long>("rows");
    a.n_columns = ar.get<int>("columns");
    a.h5_path = ar.get_string("dataset");
  }
  return records;
}

}  // namespace

void FieldWriter::save(ArchiveWriter& ar) const {
  const Impl& m = *impl_;
  ar.put("field frames", m.frames.size());
  ar.put("next field frame", m.next_frame);
  for (const FrameRecord& f : m.frames) {
    ar.put("frame time", f.time);
    ar.put("frame step", f.step);
    ar.put("frame index", f.index);
    save_records(ar, "nodal fields", f.nodal);
    for (const auto& c : f.cell) save_records(ar, "cell fields", c);
    for (const auto& p : f.point) save_records(ar, "point fields", p);
  }
}

FieldWriter::FieldWriter(const std::string& directory, const Mesh& mesh, const std::vector<InterfacePoints>& interfaces,
                         ArchiveReader& state)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.setup(directory, mesh, interfaces);
  const std::size_t n = state.get<std::size_t>("field frames");
  m.next_frame = state.get<int>("next field frame");
  if (n > static_cast<std::size_t>(std::max(0, m.next_frame))) state.fail("corrupt field-frame list");
  for (std::size_t k = 0; k < n; ++k) {
    FrameRecord f;
    f.time = state.get<double>("frame time");
    f.step = state.get<int>("frame step");
    f.index = state.get<int>("frame index");
    f.nodal = load_records(state, "nodal fields");
    for (std::size_t b = 0; b < m.blocks.size(); ++b) f.cell.push_back(load_records(state, "cell fields"));
    for (std::size_t i = 0; i < m.interfaces.size(); ++i) f.point.push_back(load_records(state, "point fields"));
    m.frames.push_back(std::move(f));
  }
  QuietHdf5Errors quiet;
  Handle fapl(file_access_without_locking(), H5Pclose);
  m.file = H5Fopen(m.h5_path.c_str(), H5F_ACC_RDWR, fapl.get());
  if (m.file < 0) throw CheckpointError(m.h5_path + ": cannot reopen the field file of the run to restart");
  m.finish_opening([&] {
    // Every listed dataset must be there; frames written after the
    // checkpoint are unlinked (their space is not reclaimed: h5repack does).
    for (const FrameRecord& f : m.frames) {
      std::vector<const AttributeRecord*> all;
      for (const auto& a : f.nodal) all.push_back(&a);
      for (const auto& c : f.cell)
        for (const auto& a : c) all.push_back(&a);
      for (const auto& p : f.point)
        for (const auto& a : p) all.push_back(&a);
      for (const AttributeRecord* a : all) {
        Handle d(H5Dopen2(m.file, a->h5_path.c_str(), H5P_DEFAULT), H5Dclose);
        if (!d.valid()) throw CheckpointError(m.h5_path + ": lacks " + a->h5_path + ", which the checkpoint lists");
      }
    }
    Handle frames(H5Gopen2(m.file, "frames", H5P_DEFAULT), H5Gclose);
    if (!frames.valid()) throw CheckpointError(m.h5_path + ": has no /frames group");
    H5G_info_t info;
    if (H5Gget_info(frames.get(), &info) < 0) hdf5_failure(m.h5_path, "list /frames");
    std::vector<std::string> later;
    for (hsize_t k = 0; k < info.nlinks; ++k) {
      char name[64] = {0};
      if (H5Lget_name_by_idx(frames.get(), ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name, H5P_DEFAULT) < 0)
        hdf5_failure(m.h5_path, "list /frames");
      char* end = nullptr;
      const long index = std::strtol(name, &end, 10);
      if (end != name && *end == '\0' && index >= m.next_frame) later.emplace_back(name);
    }
    for (const std::string& name : later)
      if (H5Ldelete(frames.get(), name.c_str(), H5P_DEFAULT) < 0) hdf5_failure(m.h5_path, "unlink /frames/" + name);
  });
}

FieldWriter::~FieldWriter() {
  if (impl_ && impl_->file >= 0) {
    QuietHdf5Errors quiet;
    H5Fclose(impl_->file);
  }
}

std::string FieldWriter::h5_path() const { return impl_->h5_path; }
std::string FieldWriter::xdmf_path() const { return impl_->xdmf_path; }

void FieldWriter::Impl::write_mesh(const Mesh& mesh) {
  Handle g(create_group(file, "mesh", h5_path, "/mesh"), H5Gclose);
  write_attribute(g.get(), "dim", mesh.dim, h5_path, "/mesh");

  std::vector<double> xyz;
  xyz.reserve(3 * mesh.nodes.size());
  for (const Vec3& x : mesh.nodes) xyz.insert(xyz.end(), {x[0], x[1], x[2]});
  write_dataset(g.get(), "coordinates", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, xyz.data(),
                static_cast<hsize_t>(n_nodes), 3, h5_path, "/mesh/coordinates");

  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const Block& blk = blocks[b];
    const std::string where = "/mesh/" + blk.group;
    Handle bg(create_group(g.get(), blk.group, h5_path, where), H5Gclose);
    write_attribute(bg.get(), "name", blk.name, h5_path, where);
    write_attribute(bg.get(), "cell_type", std::string(blk.cell.name), h5_path, where);
    static_assert(sizeof(int) == 4, "connectivity is stored as 32-bit integers");
    write_dataset(bg.get(), "connectivity", H5T_STD_I32LE, H5T_NATIVE_INT, mesh.blocks[b].connectivity.data(),
                  static_cast<hsize_t>(blk.n_elements), static_cast<hsize_t>(blk.cell.n_nodes), h5_path,
                  where + "/connectivity");
  }
}

void FieldWriter::Impl::write_interfaces(const Mesh& mesh) {
  if (interfaces.empty()) return;
  Handle g(create_group(file, "interfaces", h5_path, "/interfaces"), H5Gclose);
  for (const Interface& ifc : interfaces) {
    const std::string where = "/interfaces/" + ifc.group;
    Handle ig(create_group(g.get(), ifc.group, h5_path, where), H5Gclose);
    write_attribute(ig.get(), "name", ifc.name, h5_path, where);
    std::vector<double> xyz;
    xyz.reserve(3 * ifc.nodes.size());
    for (int n : ifc.nodes) {
      const Vec3& x = mesh.nodes[static_cast<std::size_t>(n)];
      xyz.insert(xyz.end(), {x[0], x[1], x[2]});
    }
    const auto n = static_cast<hsize_t>(ifc.n_points);
    write_dataset(ig.get(), "coordinates", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, xyz.data(), n, 3, h5_path,
                  where + "/coordinates");
    write_dataset(ig.get(), "slave_nodes", H5T_STD_I32LE, H5T_NATIVE_INT, ifc.nodes.data(), n, 1, h5_path,
                  where + "/slave_nodes");
    std::vector<int> vertices(ifc.nodes.size());
    for (std::size_t i = 0; i < vertices.size(); ++i) vertices[i] = static_cast<int>(i);
    write_dataset(ig.get(), "vertices", H5T_STD_I32LE, H5T_NATIVE_INT, vertices.data(), n, 1, h5_path,
                  where + "/vertices");
  }
}

void FieldWriter::write(const FieldFrame& frame) {
  Impl& m = *impl_;
  if (m.file < 0) throw std::logic_error("FieldWriter::write after a failed construction");

  // 1. Validate and lay out every dataset before writing any.
  std::vector<PlannedDataset> planned;
  for (const FieldArray& f : frame.nodal) plan_field(f, m.n_nodes, "nodal", "nodal", planned);
  std::set<std::string> blocks_seen;
  for (const BlockFields& bf : frame.blocks) {
    const auto it = m.block_index.find(bf.block);
    if (it == m.block_index.end()) {
      std::string known;
      for (const auto& b : m.blocks) known += (known.empty() ? "'" : ", '") + b.name + "'";
      throw std::invalid_argument("FieldWriter: cell fields for unknown block '" + bf.block +
                                  "' (the mesh has " + (known.empty() ? "no blocks" : known) + ")");
    }
    if (!blocks_seen.insert(bf.block).second) {
      throw std::invalid_argument("FieldWriter: cell fields for block '" + bf.block + "' given twice");
    }
    const Impl::Block& blk = m.blocks[it->second];
    const std::size_t first = planned.size();
    for (const FieldArray& f : bf.cell) {
      plan_field(f, blk.n_elements, blk.group, "block '" + blk.name + "' cell", planned);
    }
    for (std::size_t i = first; i < planned.size(); ++i) planned[i].block = it->second;
  }
  std::set<std::string> interfaces_seen;
  for (const InterfaceFields& inf : frame.interfaces) {
    const auto it = m.interface_index.find(inf.interface);
    if (it == m.interface_index.end()) {
      std::string known;
      for (const auto& i : m.interfaces) known += (known.empty() ? "'" : ", '") + i.name + "'";
      throw std::invalid_argument("FieldWriter: point fields for unknown interface '" + inf.interface +
                                  "' (the writer has " + (known.empty() ? "no interfaces" : known) + ")");
    }
    if (!interfaces_seen.insert(inf.interface).second) {
      throw std::invalid_argument("FieldWriter: point fields for interface '" + inf.interface + "' given twice");
    }
    const Impl::Interface& ifc = m.interfaces[it->second];
    const std::size_t first = planned.size();
    for (const FieldArray& f : inf.point) {
      plan_field(f, ifc.n_points, "interfaces/" + ifc.group, "interface '" + ifc.name + "' point", planned);
    }
    for (std::size_t i = first; i < planned.size(); ++i) planned[i].interface = it->second;
  }
  std::set<std::pair<std::string, std::string>> links;
  for (const PlannedDataset& d : planned) {
    if (!links.emplace(d.group, d.link).second) {
      throw std::invalid_argument("FieldWriter: field '" + d.record.name + "' (dataset " + d.group + "/" +
                                  d.link + ") is given twice in one frame");
    }
  }

  // 2. Write /frames/<k> and flush.
  QuietHdf5Errors quiet;
  FrameRecord rec;
  rec.time = frame.time;
  rec.step = frame.step;
  rec.index = m.next_frame++;
  rec.cell.resize(m.blocks.size());
  rec.point.resize(m.interfaces.size());
  const std::string frame_path = "/frames/" + std::to_string(rec.index);
  Handle fg(create_group(m.file, frame_path.substr(1), m.h5_path, frame_path), H5Gclose);
  write_attribute(fg.get(), "time", frame.time, m.h5_path, frame_path);
  write_attribute(fg.get(), "step", frame.step, m.h5_path, frame_path);

  if (!frame.interfaces.empty()) {
    Handle ig(create_group(fg.get(), "interfaces", m.h5_path, frame_path + "/interfaces"), H5Gclose);
  }
  std::string open_group;
  Handle group(-1, H5Gclose);
  for (PlannedDataset& d : planned) {
    const std::string group_path = frame_path + "/" + d.group;
    if (d.group != open_group) {
      // Groups come in order (nodal first, then each block once, then each
      // interface once), so each is created once.
      group.reset(create_group(fg.get(), d.group, m.h5_path, group_path));
      open_group = d.group;
    }
    d.record.h5_path = group_path + "/" + d.link;
    write_dataset(group.get(), d.link, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d.data,
                  static_cast<hsize_t>(d.record.n_rows), static_cast<hsize_t>(d.record.n_columns), m.h5_path,
                  d.record.h5_path);
    Handle dset(H5Dopen2(group.get(), d.link.c_str(), H5P_DEFAULT), H5Dclose);
    if (!dset.valid()) hdf5_failure(m.h5_path, "reopen " + d.record.h5_path);
    write_attribute(dset.get(), "name", d.record.name, m.h5_path, d.record.h5_path);
    if (d.tensor6) {
      write_attribute(dset.get(), "components", std::string(kTensor6Components), m.h5_path, d.record.h5_path);
    }
    if (d.block >= 0) {
      rec.cell[static_cast<std::size_t>(d.block)].push_back(d.record);
    } else if (d.interface >= 0) {
      rec.point[static_cast<std::size_t>(d.interface)].push_back(d.record);
    } else {
      rec.nodal.push_back(d.record);
    }
  }
  group.close();
  fg.close();
  if (H5Fflush(m.file, H5F_SCOPE_GLOBAL) < 0) hdf5_failure(m.h5_path, "flush");

  // 3. Describe it in the .xdmf.
  m.frames.push_back(std::move(rec));
  m.write_xdmf();
}

void FieldWriter::Impl::write_xdmf() const {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<Xdmf Version=\"2.0\">\n"
    << "  <Domain>\n"
    << "    <Grid Name=\"fields\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const FrameRecord& f : frames) {
    const std::string time = format_double(f.time);
    x << "      <Grid Name=\"frame_" << f.index << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
      << "        <Time Value=\"" << time << "\"/>\n"
      << "        <Information Name=\"step\" Value=\"" << f.step << "\"/>\n";
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      const Block& blk = blocks[b];
      if (blk.n_elements == 0) continue;  // an empty topology trips some readers
      x << "        <Grid Name=\"" << xml_escape(blk.name) << "\" GridType=\"Uniform\">\n"
        << "          <Time Value=\"" << time << "\"/>\n"
        << "          <Topology TopologyType=\"" << blk.cell.xdmf_topology << "\" NumberOfElements=\""
        << blk.n_elements << "\" NodesPerElement=\"" << blk.cell.n_nodes << "\">\n";
      write_data_item(x, "            ", blk.n_elements, blk.cell.n_nodes, true,
                      "/mesh/" + blk.group + "/connectivity");
      x << "          </Topology>\n"
        << "          <Geometry GeometryType=\"XYZ\">\n";
      write_data_item(x, "            ", n_nodes, 3, false, "/mesh/coordinates");
      x << "          </Geometry>\n";
      for (const AttributeRecord& a : f.nodal) write_xdmf_attribute(x, a, "Node");
      for (const AttributeRecord& a : f.cell[b]) write_xdmf_attribute(x, a, "Cell");
      x << "        </Grid>\n";
    }
    for (std::size_t i = 0; i < interfaces.size(); ++i) {
      const Interface& ifc = interfaces[i];
      if (ifc.n_points == 0) continue;
      const std::string h5 = "/interfaces/" + ifc.group;
      x << "        <Grid Name=\"interface_" << xml_escape(ifc.name) << "\" GridType=\"Uniform\">\n"
        << "          <Time Value=\"" << time << "\"/>\n"
        << "          <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << ifc.n_points
        << "\" NodesPerElement=\"1\">\n";
      write_data_item(x, "            ", ifc.n_points, 1, true, h5 + "/vertices");
      x << "          </Topology>\n"
        << "          <Geometry GeometryType=\"XYZ\">\n";
      write_data_item(x, "            ", ifc.n_points, 3, false, h5 + "/coordinates");
      x << "          </Geometry>\n";
      for (const AttributeRecord& a : f.point[i]) write_xdmf_attribute(x, a, "Node");
      x << "        </Grid>\n";
    }
    x << "      </Grid>\n";
  }
  x << "    </Grid>\n"
    << "  </Domain>\n"
    << "</Xdmf>\n";

  const std::string tmp = xdmf_path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << x.str();
    out.flush();
    if (!out) throw std::runtime_error(tmp + ": cannot write");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, xdmf_path, ec);
  if (ec) throw std::runtime_error(xdmf_path + ": cannot replace with " + tmp + ": " + ec.message());
}

std::optional<Hdf5Dataset> read_hdf5_dataset(const std::string& file, const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return std::nullopt;
  QuietHdf5Errors quiet;
  Handle fapl(file_access_without_locking(), H5Pclose);
  Handle f(H5Fopen(file.c_str(), H5F_ACC_RDONLY, fapl.get()), H5Fclose);
  if (!f.valid()) return std::nullopt;
  Handle d(H5Dopen2(f.get(), path.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.valid()) return std::nullopt;
  Handle space(H5Dget_space(d.get()), H5Sclose);
  const int rank = space.valid() ? H5Sget_simple_extent_ndims(space.get()) : -1;
  if (rank < 0) return std::nullopt;
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0 && H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr) < 0) return std::nullopt;
  Hdf5Dataset out;
  std::size_t n = 1;
  for (hsize_t dim : dims) {
    out.shape.push_back(static_cast<long long>(dim));
    n *= static_cast<std::size_t>(dim);
  }
  out.values.resize(n);
  if (n > 0 && H5Dread(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.values.data()) < 0) {
    return std::nullopt;
  }
  return out;
}

}  // namespace rhizo
