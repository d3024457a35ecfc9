#!/usr/bin/env python3
"""Check that a rhizo fields.xdmf + fields.h5 pair is consistent.

    check_xdmf.py OUT_DIR/fields.xdmf [--frames N] [--interfaces M]

Checks, as ParaView's XDMF reader would need them (layout in
core/include/rhizo/output/FieldWriter.h):
  - the .xdmf is well-formed XML (xml.etree), Xdmf Version="2.0", with one
    Domain holding a temporal collection of spatial collections, each with a
    Time and one Uniform grid per element block (each with a Time too);
  - every HDF DataItem is "file.h5:/path" with a relative file name, and that
    dataset exists with the declared Dimensions, NumberType and Precision;
  - Topology: a known TopologyType, NumberOfElements and NodesPerElement agree
    with the connectivity, whose node ids lie in [0, n_nodes);
  - Geometry is XYZ, n_nodes x 3;
  - Attributes: AttributeType matches the number of columns (Scalar 1,
    Vector 3, Tensor6 6, Tensor 9), Center="Node" has n_nodes rows and
    Center="Cell" has NumberOfElements rows;
  - frame times do not decrease, and every frame has the same grids;
  - a contact interface grid ("interface_<name>", Polyvertex): its vertices
    are 0 .. n-1, its Geometry is its own n x 3 points and equals
    /mesh/coordinates at its slave_nodes, it carries the point data
    displacement (Vector), gap, normal_traction, tangential_traction (Scalar
    in 2-D, Vector in 3-D), slip (>= 0) and status (0 open, 1 stick, 2 slip).
Prints a one-line summary and exits 0, or lists every problem and exits 1.
Needs python3 and h5py (Debian: python3-h5py).
"""
import argparse
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

TOPOLOGIES = {"Triangle": 3, "Quadrilateral": 4, "Tetrahedron": 4, "Hexahedron": 8, "Polyline": None,
              "Polyvertex": 1}
COMPONENTS = {"Scalar": 1, "Vector": 3, "Tensor6": 6, "Tensor": 9}
INTERFACE_ATTRIBUTES = {"displacement": ("Vector",), "gap": ("Scalar",), "normal_traction": ("Scalar",),
                        "tangential_traction": ("Scalar", "Vector"), "slip": ("Scalar",), "status": ("Scalar",)}


class Checker:
    def __init__(self, xdmf_path):
        self.xdmf_path = xdmf_path
        self.directory = os.path.dirname(os.path.abspath(xdmf_path))
        self.problems = []
        self.files = {}
        self.n_datasets = 0
        self.n_interface_grids = 0

    def problem(self, where, what):
        self.problems.append(f"{self.xdmf_path}: {where}: {what}")

    def h5(self, name):
        if name not in self.files:
            self.files[name] = h5py.File(os.path.join(self.directory, name), "r")
        return self.files[name]

    def reference(self, item):
        """(file name, dataset path) of an HDF DataItem, or None."""
        ref = (item.text or "").strip() if item is not None else ""
        return tuple(ref.split(":", 1)) if ":" in ref else None

    def data_item(self, item, where, number_type):
        """Checks one DataItem; returns its dataset (numpy array) or None."""
        if item is None:
            self.problem(where, "no DataItem")
            return None
        if item.get("Format") != "HDF":
            self.problem(where, f"Format={item.get('Format')!r}, expected 'HDF'")
            return None
        ref = (item.text or "").strip()
        if ":" not in ref:
            self.problem(where, f"DataItem text {ref!r} is not file.h5:/path")
            return None
        file_name, path = ref.split(":", 1)
        if os.path.isabs(file_name):
            self.problem(where, f"absolute file name {file_name!r}; the pair must be relocatable")
        try:
            f = self.h5(file_name)
        except OSError as e:
            self.problem(where, f"cannot open {file_name}: {e}")
            return None
        if path not in f or not isinstance(f[path], h5py.Dataset):
            self.problem(where, f"dataset {path} does not exist in {file_name}")
            return None
        ds = f[path]
        self.n_datasets += 1
        dims = tuple(int(d) for d in item.get("Dimensions", "").split())
        if ds.shape != dims:
            self.problem(where, f"{path} has shape {ds.shape}, the XDMF says {dims}")
        nt, precision = item.get("NumberType", "Float"), int(item.get("Precision", "4"))
        if nt != number_type:
            self.problem(where, f"NumberType={nt}, expected {number_type}")
        kind = "i" if nt == "Int" else "f"
        if ds.dtype.kind != kind or ds.dtype.itemsize != precision:
            self.problem(where, f"{path} is {ds.dtype}, the XDMF says {nt} with Precision={precision}")
        return ds[()]

    def uniform_grid(self, grid, where, time):
        name = grid.get("Name")
        where = f"{where} / grid '{name}'"
        if grid.get("GridType") != "Uniform":
            self.problem(where, f"GridType={grid.get('GridType')!r}, expected 'Uniform'")
        t = grid.find("Time")
        if t is None or float(t.get("Value")) != time:
            self.problem(where, "missing Time or Time differs from its collection's")

        geometry = grid.find("Geometry")
        n_nodes = None
        xyz = None
        if geometry is None or geometry.get("GeometryType") != "XYZ":
            self.problem(where, "Geometry missing or not GeometryType='XYZ'")
        else:
            xyz = self.data_item(geometry.find("DataItem"), where + " / Geometry", "Float")
            if xyz is not None:
                if xyz.ndim != 2 or xyz.shape[1] != 3:
                    self.problem(where, f"coordinates have shape {xyz.shape}, expected (n_nodes, 3)")
                n_nodes = xyz.shape[0]

        topology = grid.find("Topology")
        n_elements = None
        conn = None
        if topology is None:
            self.problem(where, "no Topology")
        else:
            ttype = topology.get("TopologyType")
            if ttype not in TOPOLOGIES:
                self.problem(where, f"TopologyType={ttype!r} is not one rhizo writes")
            n_elements = int(topology.get("NumberOfElements", "-1"))
            npe = int(topology.get("NodesPerElement", "-1"))
            expected_npe = TOPOLOGIES.get(ttype) or 2  # Polyline: line2 segments
            if npe != expected_npe:
                self.problem(where, f"NodesPerElement={npe}, expected {expected_npe} for {ttype}")
            conn = self.data_item(topology.find("DataItem"), where + " / Topology", "Int")
            if conn is not None:
                if conn.shape != (n_elements, npe):
                    self.problem(where, f"connectivity shape {conn.shape} != ({n_elements}, {npe})")
                if n_nodes is not None and conn.size and (conn.min() < 0 or conn.max() >= n_nodes):
                    self.problem(where, f"node ids in [{conn.min()}, {conn.max()}], outside [0, {n_nodes})")

        names = set()
        values_of = {}
        for attr in grid.findall("Attribute"):
            aname = attr.get("Name")
            awhere = f"{where} / attribute '{aname}'"
            if aname in names:
                self.problem(awhere, "duplicate attribute name")
            names.add(aname)
            atype, center = attr.get("AttributeType"), attr.get("Center")
            values = self.data_item(attr.find("DataItem"), awhere, "Float")
            if values is None:
                continue
            if atype not in COMPONENTS:
                self.problem(awhere, f"AttributeType={atype!r}, expected one of {sorted(COMPONENTS)}")
            elif values.ndim != 2 or values.shape[1] != COMPONENTS[atype]:
                self.problem(awhere, f"shape {values.shape} does not fit AttributeType={atype}")
            rows = {"Node": n_nodes, "Cell": n_elements}.get(center, "bad")
            if rows == "bad":
                self.problem(awhere, f"Center={center!r}, expected 'Node' or 'Cell'")
            elif rows is not None and values.shape[0] != rows:
                self.problem(awhere, f"{values.shape[0]} rows, expected {rows} ({center} data)")
            if not np.all(np.isfinite(values)):
                print(f"{self.xdmf_path}: note: {awhere} holds NaN or infinite values", file=sys.stderr)
            values_of[aname] = (atype, center, values)

        if name is not None and name.startswith("interface_"):
            self.interface_grid(grid, where, conn, xyz if n_nodes is not None else None, values_of)

    def interface_grid(self, grid, where, conn, xyz, values_of):
        """The extra checks of a contact interface grid (FieldWriter.h)."""
        self.n_interface_grids += 1
        topology = grid.find("Topology")
        if topology is None or topology.get("TopologyType") != "Polyvertex":
            self.problem(where, "an interface grid must have TopologyType='Polyvertex'")
            return
        if conn is not None and not np.array_equal(conn.reshape(-1), np.arange(conn.size)):
            self.problem(where, "Polyvertex vertices are not 0 .. n-1")
        if xyz is not None:
            ref = self.reference(grid.find("Geometry").find("DataItem"))
            if ref is not None:
                file_name, path = ref
                group = path.rsplit("/", 1)[0]
                f = self.h5(file_name)
                if group + "/slave_nodes" not in f or "/mesh/coordinates" not in f:
                    self.problem(where, f"{group}/slave_nodes or /mesh/coordinates missing")
                else:
                    nodes = f[group + "/slave_nodes"][()].reshape(-1)
                    mesh_xyz = f["/mesh/coordinates"][()]
                    if nodes.shape[0] != xyz.shape[0]:
                        self.problem(where, f"{nodes.shape[0]} slave nodes for {xyz.shape[0]} points")
                    elif nodes.size and (nodes.min() < 0 or nodes.max() >= mesh_xyz.shape[0]):
                        self.problem(where, f"slave node ids outside [0, {mesh_xyz.shape[0]})")
                    elif not np.array_equal(mesh_xyz[nodes], xyz):
                        self.problem(where, "point coordinates differ from /mesh/coordinates at the slave nodes")
        for aname, types in INTERFACE_ATTRIBUTES.items():
            if aname not in values_of:
                self.problem(where, f"interface attribute '{aname}' missing")
                continue
            atype, center, values = values_of[aname]
            if atype not in types or center != "Node":
                self.problem(where, f"'{aname}' is {atype} Center={center}, expected {'/'.join(types)} Node")
        if "status" in values_of:
            status = values_of["status"][2]
            if not np.all(np.isin(status, (0.0, 1.0, 2.0))):
                self.problem(where, f"status values {sorted(set(status.reshape(-1)))} not all in {{0, 1, 2}}")
        if "slip" in values_of and np.any(values_of["slip"][2] < 0.0):
            self.problem(where, "negative accumulated slip")

    def run(self, expected_frames=None, expected_interfaces=None):
        try:
            root = ET.parse(self.xdmf_path).getroot()
        except (ET.ParseError, OSError) as e:
            self.problem("XML", str(e))
            return 0
        if root.tag != "Xdmf" or root.get("Version") != "2.0":
            self.problem("root", f"<{root.tag} Version={root.get('Version')!r}>, expected <Xdmf Version='2.0'>")
        domains = root.findall("Domain")
        if len(domains) != 1:
            self.problem("root", f"{len(domains)} Domain elements, expected 1")
            return 0
        temporal = domains[0].findall("Grid")
        if len(temporal) != 1 or temporal[0].get("CollectionType") != "Temporal":
            self.problem("Domain", "expected one Grid with CollectionType='Temporal'")
            return 0
        frames = temporal[0].findall("Grid")
        last_time = None
        first_grids = None
        for k, spatial in enumerate(frames):
            where = f"frame {k} ('{spatial.get('Name')}')"
            if spatial.get("GridType") != "Collection" or spatial.get("CollectionType") != "Spatial":
                self.problem(where, "expected GridType='Collection' CollectionType='Spatial'")
            t = spatial.find("Time")
            if t is None:
                self.problem(where, "no Time")
                continue
            time = float(t.get("Value"))
            if last_time is not None and time < last_time:
                self.problem(where, f"time {time} is before the previous frame's {last_time}")
            last_time = time
            grids = [g.get("Name") for g in spatial.findall("Grid")]
            if first_grids is None:
                first_grids = grids
            elif grids != first_grids:
                self.problem(where, f"grids {grids} differ from frame 0's {first_grids}")
            for grid in spatial.findall("Grid"):
                self.uniform_grid(grid, where, time)
        if expected_frames is not None and len(frames) != expected_frames:
            self.problem("Domain", f"{len(frames)} frames, expected {expected_frames}")
        if expected_interfaces is not None and frames:
            n = sum(1 for g in frames[0].findall("Grid") if (g.get("Name") or "").startswith("interface_"))
            if n != expected_interfaces:
                self.problem("frame 0", f"{n} interface grids, expected {expected_interfaces}")
        return len(frames)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("xdmf", help="path to fields.xdmf")
    parser.add_argument("--frames", type=int, help="expected number of frames")
    parser.add_argument("--interfaces", type=int, help="expected number of interface grids per frame")
    args = parser.parse_args()
    checker = Checker(args.xdmf)
    n_frames = checker.run(args.frames, args.interfaces)
    for f in checker.files.values():
        f.close()
    if checker.problems:
        print("\n".join(checker.problems), file=sys.stderr)
        print(f"{args.xdmf}: {len(checker.problems)} problem(s)", file=sys.stderr)
        return 1
    print(f"{args.xdmf}: OK, {n_frames} frame(s), {checker.n_interface_grids} interface grid entries, "
          f"{checker.n_datasets} dataset references checked")
    return 0


if __name__ == "__main__":
    sys.exit(main())
