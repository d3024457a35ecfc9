// Field output: fields.h5 (HDF5) with fields.xdmf (XDMF 2 temporal collection)
// that ParaView opens with its XDMF reader.
//
// Layout of fields.h5:
//   /mesh/coordinates          n_nodes x 3 (reference)
//   /mesh/<block>/connectivity n_elem x nodes_per_cell (0-based)
//   /frames/<k>/time           scalar attribute
//   /frames/<k>/nodal/<name>   n_nodes x n_comp
//   /frames/<k>/<block>/<name> n_elem x n_comp   (cell data, averaged over
//                                                 integration points)
//   /interfaces/<i>/coordinates     n_points x 3 (reference positions of the
//                                   slave nodes of contact interface i)
//   /interfaces/<i>/slave_nodes     n_points x 1 (mesh node ids, 0-based)
//   /interfaces/<i>/vertices        n_points x 1 (0 .. n_points-1, the
//                                   Polyvertex topology)
//   /frames/<k>/interfaces/<i>/<name>  n_points x n_comp (point data)
// The XDMF file is rewritten after every frame, so a run stopped at any point
// leaves a readable pair. Only rank 0 writes (the caller gathers).
//
// How a field is stored, by its number of components c (XDMF AttributeType):
//   1 Scalar, 3 Vector, 9 Tensor (row-major)   stored as given, n x c
//   6 Tensor6   given xx yy zz xy yz xz (FieldArray), stored in XDMF's order
//               xx xy xz yy yz zz; the dataset's "components" attribute says so
//   any other c split into c scalar datasets <name>_0 .. <name>_{c-1}, n x 1
//               (ParaView reads no other shape reliably)
// Connectivity is 32-bit int, everything else 64-bit float. A block's group
// name is its mesh name with characters outside [A-Za-z0-9_.-] replaced by
// '_' (made unique, and never "coordinates", "nodal" or "interfaces"); the
// group's "name" attribute and the XDMF grid name keep the mesh name. Blocks
// without elements are stored but left out of the XDMF. Interface groups are
// named the same way (unique among interfaces); the XDMF grid of interface
// <name> is "interface_<name>", a Polyvertex grid over its points, left out
// when the interface has no points.
//
// Errors (a field of the wrong size, an unknown block or interface, a
// duplicate name, a slave node outside the mesh, an
// HDF5 or file-system failure) throw std::invalid_argument or
// std::runtime_error naming the field and the file; a frame that fails
// validation writes nothing.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rhizo/common/Archive.h"
#include "rhizo/mesh/Mesh.h"

namespace rhizo {

struct FieldArray {
  std::string name;           ///< e.g. "displacement", "cauchy_stress"
  int n_components = 1;       ///< 1 scalar, 3 vector, 6 symmetric tensor (xx yy zz xy yz xz), 9 tensor
  std::vector<double> values; ///< row-major, n_items * n_components
};

struct BlockFields {
  std::string block;
  std::vector<FieldArray> cell;
};

/// The points of one contact interface, one per slave node, in the order of
/// the interface's points (ContactInterface::slave_nodes()).
struct InterfacePoints {
  std::string name;        ///< interface name (Model::interfaces)
  std::vector<int> nodes;  ///< mesh node id of each point
};

struct InterfaceFields {
  std::string interface;
  std::vector<FieldArray> point;  ///< n_points x n_components each
};

struct FieldFrame {
  double time = 0.0;
  int step = 0;
  std::vector<FieldArray> nodal;
  std::vector<BlockFields> blocks;
  std::vector<InterfaceFields> interfaces;
};

class FieldWriter {
public:
  /// Creates (truncates) directory/fields.h5 and writes the mesh and the
  /// points of every contact interface.
  FieldWriter(const std::string& directory, const Mesh& mesh,
              const std::vector<InterfacePoints>& interfaces = {});
  /// Restart (issue 14): reopens directory/fields.h5 of an earlier run of
  /// the same mesh with the frames that `state` (written by save()) lists;
  /// frames the earlier run wrote after it are unlinked. Throws
  /// CheckpointError if the file lacks a listed frame.
  FieldWriter(const std::string& directory, const Mesh& mesh, const std::vector<InterfacePoints>& interfaces,
              ArchiveReader& state);
  ~FieldWriter();
  FieldWriter(const FieldWriter&) = delete;
  FieldWriter& operator=(const FieldWriter&) = delete;

  /// Appends a frame, flushes the HDF5 file and rewrites fields.xdmf.
  void write(const FieldFrame& frame);
  /// The frames written so far (their times, steps and datasets), for a
  /// checkpoint.
  void save(ArchiveWriter& ar) const;

  /// Paths of the pair (directory/fields.h5, directory/fields.xdmf).
  std::string h5_path() const;
  std::string xdmf_path() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A dataset read back from an HDF5 file: its shape and its values converted
/// to double, row-major. For tests and post-processing checks.
struct Hdf5Dataset {
  std::vector<long long> shape;
  std::vector<double> values;
};

/// Reads dataset `path` (e.g. "/frames/0/nodal/displacement") of `file`;
/// std::nullopt if the file or the dataset does not exist or is unreadable.
/// Opens the file read-only without locking, so it works while a FieldWriter
/// holds the file open.
std::optional<Hdf5Dataset> read_hdf5_dataset(const std::string& file, const std::string& path);

}  // namespace rhizo
