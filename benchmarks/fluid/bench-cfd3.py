#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Time per time step of couplet-fluid against OpenFOAM's pimpleFoam on Turek-Hron CFD3:
the identical mesh, schemes and PIMPLE settings, a static and a moving mesh, one core each.

    python3 benchmarks/fluid/bench-cfd3.py                      # medium mesh, 300 steps
    python3 benchmarks/fluid/bench-cfd3.py --level coarse --steps 100 --keep /tmp/b
    python3 benchmarks/fluid/bench-cfd3.py --level coarse --dt 0.002 --steps 500 --ramp 2 \\
            --cases static --skip 0 --keep /tmp/trace         # the CI force trace

Steps: (1) the mesh: config-examples/turek-hron-cfd/make-mesh.py --level LEVEL --foam
KEEP/mesh (gmsh -> gmshToFoam -> patch types -> checkMesh); BOTH solvers read that same
OpenFOAM polyMesh (couplet-fluid: `mesh: {file: KEEP/mesh/constant/polyMesh}`). (2) per
case (static, moving) a pimpleFoam case folder KEEP/CASE/openfoam and a couplet-fluid case
KEEP/CASE/couplet/case.yml, both written from the tables SETTINGS, SOLVERS, PIMPLE, FLOW and
MOTION below. (3) the runs, one after the other, each `nice -n 10` (the same level), no
mpirun, OMP_NUM_THREADS=1; this script reads each solver's output line by line and notes,
when a step's line arrives, the wall clock and the process's CPU time (/proc/PID/stat).
(4) a table: s/step over steps SKIP+1 ... N-1 (the first --skip steps are the start-up, the
last step writes fields), as each code reports it (pimpleFoam: differences of
ExecutionTime, its CPU time; couplet-fluid: the step times of its progress lines) and as
measured here for both alike (wall and CPU between the step lines), the ratios
OpenFOAM / Couplet, mean pressure (and momentum, mesh-motion) iterations per step, and
drag and lift on cylinder + flap (N/m) at the last step of both.

The flow: CFD3 (mean inflow 2 m/s, parabolic, nu 1e-3, rho 1000), dt 0.001, N steps from
rest at t = 0; by default the inflow starts impulsively (--ramp 0: no ramp), so that the
timed steps are of a developing wake rather than of a nearly still fluid (the benchmark's
2 s ramp would leave the inflow at 5 % of its value after 300 steps). --ramp 2 gives the
benchmark's (1 - cos(pi t / 2)) / 2.

Moving mesh: the points of the obstacle (cylinder and flap, rigidly) oscillate, d = (0,
0.002, 0) sin(2 pi 5 t); inlet, outlet, top and bottom are fixed (see MOTION for why the
cylinder moves too); displacement Laplacian with inverse-distance
diffusivity from flap and cylinder. pimpleFoam: dynamicMotionSolverFvMesh,
displacementLaplacian, `inverseDistance (flap cylinder)` (recomputed every step, as
OpenFOAM does); couplet-fluid: the same, its distance taken once on the initial mesh. Walls
are movingWallVelocity in pimpleFoam (the no-slip velocity of the moving wall, as
couplet-fluid's no-slip). PIMPLE correctPhi is off in pimpleFoam (couplet-fluid has no
pcorr projection): the same algorithm, and pimpleFoam spared a Poisson solve per step.

Needs gmsh, OpenFOAM v1912+ (pimpleFoam, gmshToFoam, checkMesh; exprFixedValue for the
inflow) and a built couplet-fluid (--couplet, else $COUPLET_FLUID, else the build folders
next to this source tree). OpenFOAM is a yardstick only: nothing in CI runs this script.
"""
import argparse
import importlib.util
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
THCFD = os.path.join(ROOT, "config-examples", "turek-hron-cfd")

# ---------------------------------------------------------------------------------------
# 1. The settings, one table for both codes: (OpenFOAM's entry, couplet-fluid's entry).
# ---------------------------------------------------------------------------------------
SETTINGS = {
    # fvSchemes                       couplet-fluid `schemes`
    "ddt": ("backward", {"time": "backward"}),
    "grad": ("Gauss linear", {"gradient": "gauss-linear", "gradient-limiter": 0}),
    "div(phi,U)": ("Gauss linearUpwind grad(U)", {"convection": "linear-upwind"}),
    "div((nuEff*dev2(T(grad(U)))))": ("Gauss linear", {}),   # couplet-fluid: always this
    "laplacian": ("Gauss linear corrected", {"laplacian-limiter": 1}),
    "interpolation": ("linear", {}),
    "snGrad": ("corrected", {}),
}
PIMPLE = {  # fvSolution PIMPLE                couplet-fluid `pimple`
    "nOuterCorrectors": (1, "outer-correctors"),
    "nCorrectors": (2, "correctors"),
    "nNonOrthogonalCorrectors": (1, "non-orthogonal-correctors"),
    "momentumPredictor": (True, "momentum-predictor"),
    "consistent": (False, None),     # couplet-fluid: PISO/PIMPLE, no SIMPLEC option
}
# Linear solvers: tolerance (residual normalised as OpenFOAM's), relTol, and each code's
# method. p: OpenFOAM's GAMG with its usual GaussSeidel smoother; Couplet PCG + its AMG.
# U: BiCGStab + DILU in both. cellDisplacement (moving mesh): as p, relTol 0.
GAMG = {"solver": "GAMG", "smoother": "GaussSeidel"}
PBICG = {"solver": "PBiCGStab", "preconditioner": "DILU"}
SOLVERS = {
    #                  tol    relTol  OpenFOAM  couplet-fluid        couplet-fluid key
    "p":               (1e-6, 0.01,   GAMG,  {"method": "pcg", "preconditioner": "amg"}, "p"),
    "pFinal":          (1e-6, 0.0,    GAMG,  {"method": "pcg", "preconditioner": "amg"}, "p-final"),
    "U":               (1e-8, 0.1,    PBICG, {"method": "bicgstab", "preconditioner": "dilu"}, "U"),
    "UFinal":          (1e-8, 0.0,    PBICG, {"method": "bicgstab", "preconditioner": "dilu"}, "U-final"),
    "cellDisplacement": (1e-6, 0.0,   GAMG,  {"method": "pcg", "preconditioner": "amg"}, None),
}
# Flow (CFD3); `ramp` and `dt` from the command line.
FLOW = {"rho": 1000.0, "nu": 1e-3, "Umean": 2.0, "H": 0.41, "CofR": (0.2, 0.2, 0.0)}
# Moving case: point displacement of each patch (None: fixed); amplitude (m), frequency (Hz).
# Cylinder and flap move together, rigidly: with the cylinder fixed the two codes would
# disagree at the 4 points the two patches share (pimpleFoam: the patch later in the
# boundary file, the flap, wins; couplet-fluid: `fixed` wins), and the cylinder cell next
# to the flap's root would be squeezed to 0.2 of its length.
OSC = ((0.0, 0.002, 0.0), 5.0)
MOTION = {"flap": OSC, "cylinder": OSC, "inlet": None, "outlet": None, "top": None, "bottom": None}
DISTANCE_PATCHES = ("flap", "cylinder")
WALLS = ("top", "bottom", "cylinder", "flap")
FORCE_PATCHES = ("cylinder", "flap")


def load(name, path):
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def foam_bool(b):
    return "yes" if b else "no"


# ---------------------------------------------------------------------------------------
# 2. The pimpleFoam case
# ---------------------------------------------------------------------------------------
HEADER = "FoamFile\n{{\n    version     2.0;\n    format      ascii;\n    class       {cls};\n    object      {obj};\n}}\n"
NOTE = "// Written by benchmarks/fluid/bench-cfd3.py from its settings tables.\n"


def foam_file(path, cls, obj, body):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(HEADER.format(cls=cls, obj=obj) + NOTE + "\n" + body)


def foam_solver(name, moving):
    tol, rel, method, _, _ = SOLVERS[name]
    lines = [f"        {k:<15} {v};" for k, v in method.items()]
    lines += [f"        tolerance       {tol:g};", f"        relTol          {rel:g};"]
    key = '"cellDisplacement.*"' if name == "cellDisplacement" else name   # and cellDisplacementFinal
    return f"    {key}\n    {{\n" + "\n".join(lines) + "\n    }\n"


def write_foam_case(case, polymesh, a, moving):
    if os.path.exists(case):
        shutil.rmtree(case)
    shutil.copytree(polymesh, os.path.join(case, "constant", "polyMesh"))
    n, dt = a.steps, a.dt
    end = n * dt
    s = SETTINGS
    # controlDict: fixed dt, fields written only at the end, forces every step
    cofr = " ".join(f"{x:g}" for x in FLOW["CofR"])
    foam_file(os.path.join(case, "system", "controlDict"), "dictionary", "controlDict", f"""\
application     pimpleFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         {end!r};
deltaT          {dt!r};
adjustTimeStep  no;
writeControl    timeStep;
writeInterval   {n};
purgeWrite      0;
writeFormat     ascii;
writePrecision  10;
writeCompression off;
timeFormat      general;
timePrecision   10;
runTimeModifiable false;

functions
{{
    forces
    {{
        type            forces;
        libs            ("libforces.so");
        writeControl    timeStep;
        writeInterval   1;
        patches         ({' '.join(FORCE_PATCHES)});
        rho             rhoInf;
        rhoInf          {FLOW['rho']:g};
        CofR            ({cofr});
        log             false;
    }}
}}
""")
    foam_file(os.path.join(case, "system", "fvSchemes"), "dictionary", "fvSchemes", f"""\
ddtSchemes           {{ default {s['ddt'][0]}; }}
gradSchemes          {{ default {s['grad'][0]}; }}
divSchemes
{{
    default         none;
    div(phi,U)      {s['div(phi,U)'][0]};
    div((nuEff*dev2(T(grad(U))))) {s['div((nuEff*dev2(T(grad(U)))))'][0]};
}}
laplacianSchemes     {{ default {s['laplacian'][0]}; }}
interpolationSchemes {{ default {s['interpolation'][0]}; }}
snGradSchemes        {{ default {s['snGrad'][0]}; }}
wallDist             {{ method meshWave; }}
""")
    solvers = "".join(foam_solver(k, moving) for k in ("p", "pFinal", "U", "UFinal"))
    if moving:
        solvers += foam_solver("cellDisplacement", moving)
    pimple = "\n".join(f"    {k:<25} {foam_bool(v) if isinstance(v, bool) else v};" for k, (v, _) in PIMPLE.items())
    if moving:
        pimple += "\n    correctPhi                no;\n    moveMeshOuterCorrectors   no;\n    checkMeshCourantNo        no;"
    foam_file(os.path.join(case, "system", "fvSolution"), "dictionary", "fvSolution",
              f"solvers\n{{\n{solvers}}}\n\nPIMPLE\n{{\n{pimple}\n}}\n")
    foam_file(os.path.join(case, "constant", "transportProperties"), "dictionary", "transportProperties",
              f"transportModel  Newtonian;\nnu              {FLOW['nu']:g};\n")
    foam_file(os.path.join(case, "constant", "turbulenceProperties"), "dictionary", "turbulenceProperties",
              "simulationType  laminar;\n")
    # 0/U: the parabolic inflow by exprFixedValue (no compiler needed), at the face centres
    # and the new time level; ramp (1 - cos(pi t / R)) / 2 for t < R, none for R = 0.
    h, um = FLOW["H"], FLOW["Umean"]
    ramp = "1" if a.ramp <= 0 else f"(time() < {a.ramp!r}) ? 0.5*(1 - cos(pi()*time()/{a.ramp!r})) : 1"
    wall = ("type            movingWallVelocity;\n        value           uniform (0 0 0);"
            if moving else "type            noSlip;")
    foam_file(os.path.join(case, "0", "U"), "volVectorField", "U", f"""\
dimensions      [0 1 -1 0 0 0 0];
internalField   uniform (0 0 0);
boundaryField
{{
    inlet
    {{
        type            exprFixedValue;
        value           uniform (0 0 0);
        variables       ("Um = {um!r}" "ramp = {ramp}");
        valueExpr       "vector(1.5*Um*4*pos().y()*({h!r} - pos().y())/({h!r}*{h!r})*ramp, 0, 0)";
    }}
    outlet          {{ type zeroGradient; }}
    "({'|'.join(WALLS)})"
    {{
        {wall}
    }}
    "(front|back)"  {{ type empty; }}
}}
""")
    foam_file(os.path.join(case, "0", "p"), "volScalarField", "p", """\
dimensions      [0 2 -2 0 0 0 0];
internalField   uniform 0;
boundaryField
{
    outlet          { type fixedValue; value uniform 0; }
    "(inlet|top|bottom|cylinder|flap)" { type zeroGradient; }
    "(front|back)"  { type empty; }
}
""")
    if moving:
        foam_file(os.path.join(case, "constant", "dynamicMeshDict"), "dictionary", "dynamicMeshDict", f"""\
dynamicFvMesh       dynamicMotionSolverFvMesh;
motionSolverLibs    ("libfvMotionSolvers.so");
motionSolver        displacementLaplacian;
displacementLaplacianCoeffs
{{
    diffusivity     inverseDistance ({' '.join(DISTANCE_PATCHES)});
}}
""")
        patches = []
        for name, m in MOTION.items():
            if m is None:
                patches.append(f"    {name:<15} {{ type fixedValue; value uniform (0 0 0); }}")
            else:
                amp, freq = m
                patches.append(f"    {name}\n    {{\n        type            oscillatingDisplacement;\n"
                               f"        amplitude       ({' '.join(f'{x:g}' for x in amp)});\n"
                               f"        omega           {2 * math.pi * freq!r};\n"
                               f"        value           uniform (0 0 0);\n    }}")
        foam_file(os.path.join(case, "0", "pointDisplacement"), "pointVectorField", "pointDisplacement",
                  "dimensions      [0 1 0 0 0 0 0];\ninternalField   uniform (0 0 0);\nboundaryField\n{\n"
                  + "\n".join(patches) + "\n    \"(front|back)\"  { type empty; }\n}\n")


# ---------------------------------------------------------------------------------------
# 3. The couplet-fluid case
# ---------------------------------------------------------------------------------------
def yaml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(yaml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k}: {yaml_value(x)}" for k, x in v.items()) + "}"
    if isinstance(v, float):
        return f"{v:g}"
    return str(v)


def couplet_solver(name):
    tol, rel, _, method, _ = SOLVERS[name]
    d = dict(method)
    d["tolerance"] = tol
    d["relative-tolerance"] = rel
    return d


def couplet_case(mesh_entry, a, moving, out_dir="results", header=""):
    """The couplet-fluid case text; mesh_entry is the `mesh:` map."""
    schemes = {}
    for _, (_, c) in SETTINGS.items():
        schemes.update(c)
    pimple = {key: v for _, (v, key) in PIMPLE.items() if key}
    solvers = {SOLVERS[k][4]: couplet_solver(k) for k in ("p", "pFinal", "U", "UFinal")}
    inflow = {"type": "parabolic-inflow", "mean": FLOW["Umean"], "direction": [1, 0, 0], "across": [0, 1, 0],
              "from": 0, "to": FLOW["H"], "ramp": a.ramp}
    lines = [header.rstrip("\n")] if header else []
    lines += [f"mesh: {yaml_value(mesh_entry)}",
              f"fluid: {{density: {FLOW['rho']:g}, viscosity: {FLOW['nu']:g}}}",
              f"time: {{end: {a.steps * a.dt!r}, step: {a.dt!r}}}",
              f"schemes: {yaml_value(schemes)}",
              f"pimple: {yaml_value(pimple)}",
              "solvers:"]
    lines += [f"  {k}: {yaml_value(v)}" for k, v in solvers.items()]
    lines += ["boundary:",
              f"  inlet: {{velocity: {yaml_value(inflow)}}}",
              "  outlet: {velocity: zero-gradient, pressure: {type: fixed-value, value: 0}}"]
    lines += [f"  {w}: {{velocity: no-slip}}" for w in WALLS]
    lines += ["  front: empty", "  back: empty"]
    if moving:
        bc = {}
        for name, m in MOTION.items():
            bc[name] = "fixed" if m is None else {"type": "oscillating", "amplitude": list(m[0]), "frequency": m[1]}
        lines += ["mesh-motion:", "  diffusivity: inverse-distance",
                  f"  distance-patches: {yaml_value(list(DISTANCE_PATCHES))}",
                  f"  boundary: {yaml_value(bc)}",
                  f"  solver: {yaml_value(couplet_solver('cellDisplacement'))}"]
    lines += [f"output: {{directory: {out_dir}, vtu-interval: 0, forces: {{obstacle: {yaml_value(list(FORCE_PATCHES))}}}}}"]
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------------------------------
# 4. Running, with a timestamp and the CPU time of the process at every step line
# ---------------------------------------------------------------------------------------
TICK = os.sysconf("SC_CLK_TCK")


def cpu_seconds(pid):
    """utime + stime of a running process (s), from /proc/PID/stat; None once it is gone."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / TICK
    except (OSError, IndexError, ValueError):
        return None


def run_stream(cmd, log_path, is_step_line, cwd=None, env=None):
    """Runs cmd (niced), its output to log_path; returns ([(wall, cpu) at each step line],
    total wall, exit code)."""
    marks = []
    print(f"  load average before: {' '.join(f'{x:.2f}' for x in os.getloadavg())}", flush=True)
    t0 = time.monotonic()
    with open(log_path, "w") as log:
        p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, bufsize=1,
                             cwd=cwd, env=env)
        for line in p.stdout:
            if is_step_line(line):
                marks.append((time.monotonic() - t0, cpu_seconds(p.pid)))
            log.write(line)
        rc = p.wait()
    print(f"  load average after:  {' '.join(f'{x:.2f}' for x in os.getloadavg())}", flush=True)
    return marks, time.monotonic() - t0, rc


def parse_foam_log(path):
    """Per step: dict(t, exec, clock, p_it, u_it, d_it) from a pimpleFoam log."""
    steps, cur = [], None
    for line in open(path, errors="replace"):
        if line.startswith("Time = "):
            cur = dict(t=float(line.split()[2]), p_it=0, u_it=0, d_it=0, p_solves=0)
        elif cur is None:
            continue
        elif "Solving for" in line:
            m = re.search(r"Solving for (\w+),.*No Iterations (\d+)", line)
            if m:
                var, it = m.group(1), int(m.group(2))
                if var == "p":
                    cur["p_it"] += it
                    cur["p_solves"] += 1
                elif var in ("Ux", "Uy", "Uz"):
                    cur["u_it"] += it
                elif var.startswith("cellDisplacement"):
                    cur["d_it"] += it
        elif line.startswith("ExecutionTime"):
            m = re.match(r"ExecutionTime = (\S+) s\s+ClockTime = (\S+) s", line)
            cur["exec"], cur["clock"] = float(m.group(1)), float(m.group(2))
            steps.append(cur)
            cur = None
    return steps


STEP_RE = re.compile(r"^step\s+(\d+)\s+t (\S+).*?\((\d+)\)\s+p \S+ \((\d+)\).*?([\d.]+) s(?: \(motion ([\d.]+)\))?\s+left")


def parse_couplet_log(path):
    """Per step: dict(t, wall, motion, p_it, u_it) from couplet-fluid's progress lines."""
    steps = []
    for line in open(path, errors="replace"):
        m = STEP_RE.match(line)
        if m:
            steps.append(dict(t=float(m.group(2)), u_it=int(m.group(3)), p_it=int(m.group(4)),
                              wall=float(m.group(5)), motion=float(m.group(6) or 0.0)))
    return steps


def last_forces_couplet(path):
    rows = [l for l in open(path) if l.strip() and not l.startswith("#")]
    v = rows[-1].split(",")
    return float(v[0]), float(v[1]), float(v[2])


def window(marks, skip, n):
    """(wall, cpu) of steps skip+1 ... n-1 from the marks (mark k-1 is step k's line)."""
    a, b = marks[skip - 1] if skip > 0 else (0.0, 0.0), marks[n - 2]
    cpu = (b[1] - a[1]) if (a[1] is not None and b[1] is not None) else float("nan")
    return b[0] - a[0], cpu


def run_case(name, a, polymesh, couplet, env, depth, cells):
    moving = name == "moving"
    base = os.path.join(a.keep, name)
    os.makedirs(base, exist_ok=True)
    n, skip = a.steps, a.skip
    timed = n - 1 - skip
    res = dict(case=name, cells=cells, timed=timed)

    # OpenFOAM
    fcase = os.path.join(base, "openfoam")
    write_foam_case(fcase, polymesh, a, moving)
    print(f"bench-cfd3: pimpleFoam, {name} mesh, {n} steps ({fcase})", flush=True)
    marks, wall, rc = run_stream(["nice", "-n", str(a.nice), "pimpleFoam", "-case", fcase],
                                 os.path.join(fcase, "log.pimpleFoam"),
                                 lambda l: l.startswith("ExecutionTime"), env=env)
    steps = parse_foam_log(os.path.join(fcase, "log.pimpleFoam"))
    if rc != 0 or len(steps) != n:
        sys.stdout.write("".join(open(os.path.join(fcase, "log.pimpleFoam")).readlines()[-30:]))
        sys.exit(f"bench-cfd3: pimpleFoam {name}: exit code {rc}, {len(steps)} of {n} steps")
    e0 = steps[skip - 1]["exec"] if skip > 0 else 0.0
    res["of_exec"] = (steps[n - 2]["exec"] - e0) / timed
    res["of_wall"], res["of_cpu"] = (x / timed for x in window(marks, skip, n))
    win = steps[skip:n - 1]
    res["of_p"] = sum(s["p_it"] for s in win) / timed
    res["of_u"] = sum(s["u_it"] for s in win) / timed
    res["of_d"] = sum(s["d_it"] for s in win) / timed
    res["of_total"] = wall
    rof = load("run_openfoam", os.path.join(THCFD, "run-openfoam.py"))
    fcsv, _ = rof.collect_forces(fcase, depth)
    last = open(fcsv).readlines()[-1].split(",")
    res["of_force"] = (float(last[0]), float(last[1]), float(last[2]))
    res["of_csv"] = fcsv

    # couplet-fluid
    ccase = os.path.join(base, "couplet")
    if os.path.exists(ccase):
        shutil.rmtree(ccase)
    os.makedirs(ccase)
    yml = os.path.join(ccase, "case.yml")
    with open(yml, "w") as f:
        f.write(couplet_case({"file": os.path.relpath(polymesh, ccase)}, a, moving,
                             header="# Written by benchmarks/fluid/bench-cfd3.py from its settings tables.\n"))
    print(f"bench-cfd3: couplet-fluid, {name} mesh, {n} steps ({yml})", flush=True)
    marks, wall, rc = run_stream(["nice", "-n", str(a.nice), couplet, "case.yml"], os.path.join(ccase, "log"),
                                 lambda l: l.startswith("step "), cwd=ccase, env=env)
    csteps = parse_couplet_log(os.path.join(ccase, "log"))
    if rc != 0 or len(csteps) != n:
        sys.stdout.write("".join(open(os.path.join(ccase, "log")).readlines()[-30:]))
        sys.exit(f"bench-cfd3: couplet-fluid {name}: exit code {rc}, {len(csteps)} of {n} steps")
    cwin = csteps[skip:n - 1]
    res["cp_report"] = sum(s["wall"] for s in cwin) / timed
    res["cp_motion"] = sum(s["motion"] for s in cwin) / timed
    res["cp_wall"], res["cp_cpu"] = (x / timed for x in window(marks, skip, n))
    res["cp_p"] = sum(s["p_it"] for s in cwin) / timed
    res["cp_u"] = sum(s["u_it"] for s in cwin) / timed
    res["cp_total"] = wall
    res["cp_csv"] = os.path.join(ccase, "results", "forces-obstacle.csv")
    res["cp_force"] = last_forces_couplet(res["cp_csv"])
    return res


def write_gmsh_case(a):
    """The static couplet-fluid case on the committed coarse .msh (for CI: no OpenFOAM, no gmsh)."""
    path = os.path.abspath(a.write_couplet_case)
    msh = os.path.join(THCFD, "turek-hron-cfd-coarse.msh")
    mm = load("make_mesh", os.path.join(THCFD, "make-mesh.py"))
    types = {k: v for k, v in mm.PATCH_TYPES.items() if v != "patch"}
    ramp = f"the benchmark's {a.ramp:g} s cosine ramp of the inflow" if a.ramp > 0 else "an impulsive start"
    header = (f"# Turek-Hron CFD3 on the committed coarse mesh (4858 cells), {a.steps} steps of {a.dt:g} s from rest\n"
              f"# to t = {a.steps * a.dt:g} s with {ramp}: the settings of benchmarks/fluid/bench-cfd3.py,\n"
              f"# written by `bench-cfd3.py --write-couplet-case FILE --dt {a.dt:g} --steps {a.steps} --ramp {a.ramp:g}`.\n"
              "# tests/integration/fluid/data/cfd3-coarse-pimplefoam.csv is pimpleFoam's force history of the same\n"
              "# case (same mesh as an OpenFOAM polyMesh, same schemes and PIMPLE settings).\n")
    name = os.path.splitext(os.path.basename(path))[0]
    text = couplet_case({"file": os.path.relpath(msh, os.path.dirname(path)), "patch-types": types}, a, False,
                        out_dir=f"results-{name}", header=header)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)
    print(f"bench-cfd3: wrote {path}")


def find_couplet(given):
    cands = [given] if given else []
    if os.environ.get("COUPLET_FLUID"):
        cands.append(os.environ["COUPLET_FLUID"])
    for b in (os.path.join(ROOT, "build"), os.path.join(os.path.dirname(ROOT), "build")):
        cands.append(os.path.join(b, "adapters", "couplet-fluid"))
    if shutil.which("couplet-fluid"):
        cands.append(shutil.which("couplet-fluid"))
    for c in cands:
        if c and os.path.isfile(c) and os.access(c, os.X_OK):
            return os.path.abspath(c)
    sys.exit("bench-cfd3: no couplet-fluid binary (give --couplet or set COUPLET_FLUID)")


def print_settings(a, couplet):
    print("settings (both codes, from the tables of this script):")
    for k, (f, c) in SETTINGS.items():
        print(f"  {k:<32} {f:<28} couplet {yaml_value(c) if c else '(the same, fixed)'}")
    print("  PIMPLE " + ", ".join(f"{k} {v}" for k, (v, _) in PIMPLE.items()))
    for k, (tol, rel, fm, cm, _) in SOLVERS.items():
        print(f"  {k:<17} tolerance {tol:g} relTol {rel:g}: OpenFOAM {' '.join(fm.values())}, "
              f"couplet {' '.join(cm.values())}")
    print(f"  CFD3: U mean {FLOW['Umean']:g} m/s parabolic, nu {FLOW['nu']:g}, dt {a.dt:g} s, {a.steps} steps from "
          f"rest, ramp {a.ramp:g} s{' (impulsive start)' if a.ramp <= 0 else ''}; nice -n {a.nice}, one core each")
    print(f"  couplet-fluid {couplet}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--level", choices=("coarse", "medium", "fine"), default="medium", help="mesh (default medium)")
    ap.add_argument("--steps", type=int, default=300, help="time steps N of each run (default 300)")
    ap.add_argument("--skip", type=int, default=20, help="first steps left out of the timing (default 20)")
    ap.add_argument("--dt", type=float, default=0.001, help="time step (default 0.001 s)")
    ap.add_argument("--ramp", type=float, default=0.0, help="inflow ramp time (default 0: impulsive start)")
    ap.add_argument("--cases", default="static,moving", help="static, moving or both (default static,moving)")
    ap.add_argument("--keep", help="folder for the meshes, cases and logs (default: a temporary one, removed)")
    ap.add_argument("--couplet", help="the couplet-fluid binary")
    ap.add_argument("--nice", type=int, default=10, help="nice level of both solvers (default 10)")
    ap.add_argument("--write-couplet-case", metavar="FILE",
                    help="only write the static couplet-fluid case of these settings on the committed coarse "
                         "Gmsh mesh (config-examples/turek-hron-cfd/turek-hron-cfd-coarse.msh, patch types "
                         "as make-mesh.py gives the polyMesh) to FILE, and exit")
    a = ap.parse_args()
    if a.write_couplet_case:
        write_gmsh_case(a)
        return
    cases = [c.strip() for c in a.cases.split(",") if c.strip()]
    if not cases or any(c not in ("static", "moving") for c in cases):
        ap.error("--cases: static, moving or static,moving")
    if a.steps < a.skip + 3:
        ap.error("--steps must exceed --skip by at least 3")
    couplet = find_couplet(a.couplet)
    for tool in ("gmsh", "pimpleFoam", "gmshToFoam", "checkMesh"):
        if shutil.which(tool) is None:
            sys.exit(f"bench-cfd3: needs {tool} on PATH")
    tmp = None
    if not a.keep:
        tmp = a.keep = tempfile.mkdtemp(prefix="bench-cfd3-")
    a.keep = os.path.abspath(a.keep)
    os.makedirs(a.keep, exist_ok=True)
    mm = load("make_mesh", os.path.join(THCFD, "make-mesh.py"))
    env = mm.foam_env()
    env["OMP_NUM_THREADS"] = "1"
    print_settings(a, couplet)

    # 1. The mesh, one polyMesh for both
    mdir = os.path.join(a.keep, "mesh")
    r = subprocess.run([sys.executable, os.path.join(THCFD, "make-mesh.py"), "--level", a.level,
                        "--output", os.path.join(a.keep, f"turek-hron-cfd-{a.level}.msh"), "--foam", mdir], env=env)
    if r.returncode != 0:
        sys.exit("bench-cfd3: meshing failed")
    polymesh = os.path.join(mdir, "constant", "polyMesh")
    rof = load("run_openfoam", os.path.join(THCFD, "run-openfoam.py"))
    depth, cells = rof.mesh_depth_and_cells(mdir)

    # 2. The runs, one after the other
    results = [run_case(c, a, polymesh, couplet, env, depth, cells) for c in cases]

    # 3. The table
    print(f"\nTurek-Hron CFD3, {a.level} mesh ({cells} cells), dt {a.dt:g} s, {a.steps} steps, timed: steps "
          f"{a.skip + 1}-{a.steps - 1}; one core each, nice -n {a.nice}")
    print("s/step as reported: OpenFOAM ExecutionTime (CPU) differences, Couplet the step times of its progress"
          " lines;\nmeasured here alike for both: wall and CPU (/proc) between the step lines\n")
    hdr = ("| case | cells | steps timed | OpenFOAM s/step | Couplet s/step | ratio OpenFOAM/Couplet | "
           "OpenFOAM wall / CPU s/step | Couplet wall / CPU s/step | ratio wall | ratio CPU | "
           "p iterations/step OpenFOAM / Couplet | U iterations/step OF / C |")
    print(hdr)
    print("|" + "---|" * (hdr.count("|") - 1))
    for r in results:
        print(f"| {r['case']} | {r['cells']} | {r['timed']} | {r['of_exec']:.4f} | {r['cp_report']:.4f} | "
              f"{r['of_exec'] / r['cp_report']:.2f} | {r['of_wall']:.4f} / {r['of_cpu']:.4f} | "
              f"{r['cp_wall']:.4f} / {r['cp_cpu']:.4f} | {r['of_wall'] / r['cp_wall']:.2f} | "
              f"{r['of_cpu'] / r['cp_cpu']:.2f} | {r['of_p']:.1f} / {r['cp_p']:.1f} | {r['of_u']:.1f} / {r['cp_u']:.1f} |")
    print()
    for r in results:
        extra = ""
        if r["case"] == "moving":
            extra = (f"; mesh motion: OpenFOAM {r['of_d']:.1f} cellDisplacement iterations/step, Couplet "
                     f"{r['cp_motion']:.4f} s/step (as reported)")
        print(f"{r['case']}: last step t = {r['of_force'][0]:g}: drag OpenFOAM {r['of_force'][1]:.6g} / Couplet "
              f"{r['cp_force'][1]:.6g} N/m, lift {r['of_force'][2]:.6g} / {r['cp_force'][2]:.6g} N/m "
              f"(Couplet t = {r['cp_force'][0]:g}); whole runs {r['of_total']:.1f} / {r['cp_total']:.1f} s wall{extra}")
        if not tmp:
            print(f"  forces: {r['of_csv']}\n          {r['cp_csv']}")
    if tmp:
        shutil.rmtree(tmp)
    else:
        print(f"\ncases and logs in {a.keep}")


if __name__ == "__main__":
    main()
