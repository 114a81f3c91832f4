#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Regenerates the CalculiX 2.20 reference files in this folder (needs `ccx` on PATH; CI
does not run this, it only reads the files):

    python3 make-reference.py

For each deck: runs ccx in a temporary directory and keeps its JOB.dat as
<job>.ccx.dat and, when the deck has *EL FILE, the nodal stresses and strains of its .frd
(blocks STRESS and TOSTRAIN, extrapolated and averaged by ccx) as <job>.ccx-nodal.csv
with header node,sxx,syy,szz,sxy,syz,sxz,exx,eyy,ezz,exy,eyz,exz (tensor shear strains,
as in the .frd).

Decks: ../elfile.inp (two distorted C3D8) and the shipped cantilever
(config-examples/solid-cantilever/cantilever.inp, 40 C3D20R) as it is (.dat) and with
"*EL FILE / S, E" added to its step (cantilever-elfile, .frd), the deck run-solid.sh
builds for its stress check.
"""
import os, shutil, subprocess, sys, tempfile

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.normpath(os.path.join(here, "..", "..", "..", ".."))
cantilever = os.path.join(root, "config-examples", "solid-cantilever", "cantilever.inp")


def frd_blocks(path, names):
    """{name: {node: [values]}} for the nodal result blocks called names (-4 NAME)."""
    blocks, current = {}, None
    with open(path) as f:
        for line in f:
            if line.startswith(" -4"):
                name = line.split()[1]
                current = blocks.setdefault(name, {}) if name in names else None
            elif line.startswith(" -3"):
                current = None
            elif current is not None and line.startswith(" -1"):
                node = int(line[3:13])
                values = [float(line[13 + 12 * i:25 + 12 * i]) for i in range((len(line.rstrip()) - 13) // 12)]
                current[node] = values
    return blocks


def run(job, text):
    with tempfile.TemporaryDirectory() as work:
        with open(os.path.join(work, job + ".inp"), "w") as f:
            f.write(text)
        subprocess.run(["ccx", job], cwd=work, check=True, stdout=subprocess.DEVNULL)
        shutil.copy(os.path.join(work, job + ".dat"), os.path.join(here, job + ".ccx.dat"))
        if "*EL FILE" in text:
            b = frd_blocks(os.path.join(work, job + ".frd"), ("STRESS", "TOSTRAIN"))
            with open(os.path.join(here, job + ".ccx-nodal.csv"), "w") as out:
                out.write("node,sxx,syy,szz,sxy,syz,sxz,exx,eyy,ezz,exy,eyz,exz\n")
                for node in sorted(b["STRESS"]):
                    # the .frd orders shear as xy, yz, zx
                    out.write(",".join([str(node)] + ["%.5E" % v for v in b["STRESS"][node] + b["TOSTRAIN"][node]]) + "\n")


def main():
    if shutil.which("ccx") is None:
        sys.exit("make-reference.py: ccx (CalculiX 2.20) is not on PATH")
    run("elfile", open(os.path.join(here, "..", "elfile.inp")).read())
    text = open(cantilever).read()
    run("cantilever", text)
    run("cantilever-elfile", text.replace("*END STEP", "*EL FILE\nS, E\n*END STEP"))
    for job in ("cantilever-elfile",):
        os.remove(os.path.join(here, job + ".ccx.dat"))  # the same as cantilever.ccx.dat


if __name__ == "__main__":
    main()
