#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Checks couplet-solid's output files with the Python standard library only.

  check-output.py arrays VTU NAME:COMPONENTS...
      the .vtu (ASCII or appended base64) parses, has these point arrays with these
      component counts, all values finite; 6-component arrays name their components
      xx yy zz xy yz xz.
  check-output.py nodal VTU REFERENCE.csv RTOL
      arrays S and E against ccx's nodal values (data/*.ccx-nodal.csv) at every node:
      |ours - ccx| <= RTOL * max |ccx| of the tensor, and Mises = von Mises of S.
  check-output.py value VTU ARRAY COMPONENT NODE EXPECTED RTOL
      one nodal value against an analytic one.
  check-output.py dat OURS REFERENCE RTOL
      JOB.dat against ccx's: the same lines character by character once every number is
      masked (so the same titles, node ids, field widths and spacing), and every number
      within RTOL of the largest magnitude in its block (ccx's round-off noise, ~1e-10 of
      the largest reaction, is not reproducible).
Prints what it compared; exit 1 with the first difference.
"""
import base64, math, re, struct, sys
import xml.etree.ElementTree as ET

TYPES = {"Float64": "d", "Float32": "f", "Int32": "i", "Int64": "q", "UInt8": "B", "UInt32": "I"}


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def read_vtu(path):
    """{name: (components, [values...])} of the point arrays, plus 'node' ids."""
    text = open(path, "rb").read().decode("ascii")
    appended = ""
    m = re.search(r'<AppendedData encoding="base64">\s*_(.*?)\s*</AppendedData>', text, re.S)
    if m:
        appended = m.group(1)
        text = text[:m.start()] + "<AppendedData/>" + text[m.end():]
    root = ET.fromstring(text)
    if root.get("byte_order") != "LittleEndian" or root.get("type") != "UnstructuredGrid":
        fail(f"{path}: not a little-endian UnstructuredGrid")
    piece = root.find("UnstructuredGrid/Piece")
    npoints = int(piece.get("NumberOfPoints"))
    arrays_ = [a for a in piece.iter("DataArray")]
    offsets = sorted(int(a.get("offset")) for a in arrays_ if a.get("format") == "appended")
    out = {}
    for a in piece.find("PointData").iter("DataArray"):
        kind = TYPES[a.get("type")]
        if a.get("format") == "ascii":
            values = [float(v) for v in a.text.split()]
        elif a.get("format") == "appended":
            start = int(a.get("offset"))
            later = [o for o in offsets if o > start]
            block = base64.b64decode(appended[start:later[0] if later else len(appended)])
            size = struct.unpack("<I", block[:4])[0]
            if size != len(block) - 4:
                fail(f"{path}: array {a.get('Name')} header says {size} bytes, block has {len(block) - 4}")
            values = list(struct.unpack("<%d%s" % (size // struct.calcsize(kind), kind), block[4:]))
        else:
            fail(f"{path}: unexpected format {a.get('format')}")
        components = int(a.get("NumberOfComponents", "1"))
        if len(values) != npoints * components:
            fail(f"{path}: array {a.get('Name')} has {len(values)} values, expected {npoints} x {components}")
        names = [a.get(f"ComponentName{c}") for c in range(components)]
        out[a.get("Name")] = (components, values, names)
    return out


def arrays(vtu, specs):
    data = read_vtu(vtu)
    for spec in specs:
        name, components = spec.split(":")
        if name not in data:
            fail(f"{vtu}: no point array {name} (has {', '.join(sorted(data))})")
        c, values, names = data[name]
        if c != int(components):
            fail(f"{vtu}: {name} has {c} components, expected {components}")
        if not all(math.isfinite(v) for v in values):
            fail(f"{vtu}: {name} has non-finite values")
        if c == 6 and names != ["xx", "yy", "zz", "xy", "yz", "xz"]:
            fail(f"{vtu}: {name} component names {names}")
        print(f"{vtu}: {name} ({c} components, {len(values) // c} nodes)")


def by_node(data):
    ids = [int(v) for v in data["node"][1]]
    return {node: i for i, node in enumerate(ids)}


def nodal(vtu, reference, rtol):
    data = read_vtu(vtu)
    index = by_node(data)
    rows = [line.strip().split(",") for line in open(reference)][1:]
    ref = {int(r[0]): [float(v) for v in r[1:]] for r in rows}
    for name, first in (("S", 0), ("E", 6)):
        scale = max(abs(v) for r in ref.values() for v in r[first:first + 6])
        worst = 0.0
        for node, r in ref.items():
            ours = data[name][1][6 * index[node]:6 * index[node] + 6]
            for c in range(6):
                worst = max(worst, abs(ours[c] - r[first + c]) / scale)
        print(f"{vtu}: {name} at {len(ref)} nodes, max |ours - ccx| / max |ccx| = {worst:.2e} (tolerance {rtol:g})")
        if worst > rtol:
            fail(f"{name} differs from {reference}")
    s, mises = data["S"][1], data["Mises"][1]
    for i in range(len(mises)):
        x = s[6 * i:6 * i + 6]
        vm = math.sqrt(0.5 * ((x[0] - x[1]) ** 2 + (x[1] - x[2]) ** 2 + (x[2] - x[0]) ** 2) + 3 * (x[3] ** 2 + x[4] ** 2 + x[5] ** 2))
        if abs(vm - mises[i]) > 1e-9 * max(1.0, vm):
            fail(f"Mises at point {i}: {mises[i]} != {vm}")


def value(vtu, name, component, node, expected, rtol):
    data = read_vtu(vtu)
    c = data[name][0]
    v = data[name][1][c * by_node(data)[node] + component]
    error = abs(v / expected - 1.0)
    print(f"{vtu}: {name}[{component}] at node {node} = {v:.6g}, expected {expected:.6g}, relative error {error:.2e} (tolerance {rtol:g})")
    if error > rtol:
        fail(f"{name} at node {node} outside the tolerance")


NUMBER = re.compile(r"[ -](?:\d\.\d+E[+-]\d\d)")


def dat(ours, reference, rtol):
    a = open(ours).read().split("\n")
    b = open(reference).read().split("\n")
    if len(a) != len(b):
        fail(f"{ours} has {len(a)} lines, {reference} {len(b)}")
    blocks, block = [], []
    for i, (x, y) in enumerate(zip(a, b)):
        if NUMBER.sub(lambda m: "#" * len(m.group(0)), x) != NUMBER.sub(lambda m: "#" * len(m.group(0)), y):
            fail(f"line {i + 1} differs in layout:\n  ours: {x!r}\n  ccx:  {y!r}")
        nx = [float(v) for v in NUMBER.findall(x)]
        ny = [float(v) for v in NUMBER.findall(y)]
        if x.startswith("          ") or re.match(r"^ {4,}\d+ ", x) or re.match(r"^ {6}\d ", x):
            block.append((i, nx, ny))
        else:
            blocks.append(block)
            block = []
            for u, v in zip(nx, ny):  # titles: the time
                if abs(u - v) > rtol * max(abs(v), 1e-300):
                    fail(f"line {i + 1}: {u} != {v}")
    blocks.append(block)
    worst = 0.0
    for block in blocks:
        if not block:
            continue
        scale = max(abs(v) for _, _, ny in block for v in ny) or 1.0
        for i, nx, ny in block:
            for u, v in zip(nx, ny):
                e = abs(u - v) / scale
                worst = max(worst, e)
                if e > rtol:
                    fail(f"line {i + 1}: {u} != {v} (block scale {scale:g})")
    print(f"{ours}: {len(a)} lines in ccx's layout, max number difference / block max = {worst:.2e} (tolerance {rtol:g})")


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    command, args = sys.argv[1], sys.argv[2:]
    if command == "arrays":
        arrays(args[0], args[1:])
    elif command == "nodal":
        nodal(args[0], args[1], float(args[2]))
    elif command == "value":
        value(args[0], args[1], int(args[2]), int(args[3]), float(args[4]), float(args[5]))
    elif command == "dat":
        dat(args[0], args[1], float(args[2]))
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
