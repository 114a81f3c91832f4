# SPDX-License-Identifier: LGPL-3.0-or-later
"""What the cases' mesh generators share (config-examples/*/make-mesh.py): running a tool,
and turning a Gmsh mesh into an OpenFOAM polyMesh checked by checkMesh (only for --foam:
OpenFOAM is a yardstick, never needed by the demo or the tests). Standard library only."""
import os
import re
import shutil
import subprocess
import sys


def run(cmd, **kw):
    """Runs cmd, returns its stdout; prints its output and exits on failure."""
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **kw)
    if r.returncode != 0:
        sys.stdout.write(r.stdout)
        sys.exit(f"make-mesh.py: {' '.join(cmd)} failed (exit code {r.returncode})")
    return r.stdout


def foam_env():
    """os.environ, plus WM_PROJECT_DIR=/usr/share/openfoam when it is unset and that folder
    exists (the Debian/Ubuntu `openfoam` package: its tools find etc/controlDict there)."""
    env = dict(os.environ)
    if "WM_PROJECT_DIR" not in env and os.path.isdir("/usr/share/openfoam/etc"):
        env["WM_PROJECT_DIR"] = "/usr/share/openfoam"
    return env


def fix_boundary(path, patch_types):
    """Sets the type (and inGroups) of every patch in an OpenFOAM polyMesh/boundary file as
    patch_types ({name: patch|wall|empty|symmetry}) says; gmshToFoam writes them all as
    `patch`."""
    text = open(path).read()

    def one(m):
        name, body = m.group(1), m.group(2)
        t = patch_types.get(name)
        if t is None:
            sys.exit(f"make-mesh.py: unexpected patch '{name}' in {path} (faces outside the physical surfaces?)")
        body = re.sub(r"^\s*(type|physicalType|inGroups)\s+[^;]*;\s*\n", "", body, flags=re.M)
        lines = [f"        type            {t};"]
        if t != "patch":
            lines.append(f"        inGroups        1({t});")
        return f"    {name}\n    {{\n" + "\n".join(lines) + "\n" + body.rstrip() + "\n    }"

    start = re.search(r"^\d+\s*\n\(", text, flags=re.M)  # the list after the FoamFile header
    if start is None:
        sys.exit(f"make-mesh.py: no patch list in {path}")
    head, tail = text[:start.end()], text[start.end():]
    tail, n = re.subn(r"^[ \t]*(\w+)[ \t]*\n\s*\{\s*\n(.*?)^\s*\}", one, tail, flags=re.M | re.S)
    if n != len(patch_types):
        sys.exit(f"make-mesh.py: {path} has {n} patches, expected {len(patch_types)}")
    open(path, "w").write(head + tail)


# Just enough of a case for gmshToFoam and checkMesh when CASE is not one already.
MINIMAL_SYSTEM = {
    "controlDict": "application pimpleFoam;\nstartFrom startTime;\nstartTime 0;\nstopAt endTime;\n"
                   "endTime 0;\ndeltaT 1;\nwriteControl timeStep;\nwriteInterval 1;\n",
    "fvSchemes": "ddtSchemes {}\ngradSchemes {}\ndivSchemes {}\nlaplacianSchemes {}\n"
                 "interpolationSchemes {}\nsnGradSchemes {}\n",
    "fvSolution": "",
}


def write_polymesh(msh, case, patch_types):
    """gmshToFoam into case/constant/polyMesh (system files written where missing), the patch
    types set, checkMesh. Returns checkMesh's log (also written to case/checkMesh.log)."""
    for tool in ("gmshToFoam", "checkMesh"):
        if shutil.which(tool) is None:
            sys.exit(f"make-mesh.py: --foam needs OpenFOAM's {tool} on PATH")
    os.makedirs(os.path.join(case, "system"), exist_ok=True)
    for name, body in MINIMAL_SYSTEM.items():
        path = os.path.join(case, "system", name)
        if not os.path.exists(path):
            open(path, "w").write("FoamFile\n{\n    version 2.0;\n    format ascii;\n"
                                  f"    class dictionary;\n    object {name};\n}}\n" + body)
    shutil.rmtree(os.path.join(case, "constant", "polyMesh"), ignore_errors=True)
    run(["gmshToFoam", os.path.abspath(msh), "-case", case], env=foam_env())
    fix_boundary(os.path.join(case, "constant", "polyMesh", "boundary"), patch_types)
    log = run(["checkMesh", "-case", case], env=foam_env())
    open(os.path.join(case, "checkMesh.log"), "w").write(log)
    return log
