#!/usr/bin/python3
"""An independent solver for the breakwater case: OpenFOAM's interFoam (two-phase VOF, finite
volume; Debian 12's `openfoam` package, v1912) on cpm's flume geometry, to check cpm's K_T and K_R
against Navier-Stokes solved another way (docs/validation.md, Wave flume, sessions 54-55). Not
part of the build or the tests.

  apt-get install openfoam                      # once (not in scripts/install_deps.sh)
  scripts/reference/openfoam_flume.py CASE SPACING [--flume short|long|full] [--end T]
      [--model laminar|kOmegaSST] [--run | --resume]
  scripts/reference/openfoam_gauges.py CASE RUN_DIR   # eta at E1-E3 as a cpm run folder
  scripts/gauge_crests.py RUN_DIR --windows 0 0.05 0.1 --shape

`--flume short` (the default; input/ladder/breakwater_short.yaml): a 2D flume from x = -1.9 to
0.8 m, end 1.2 s (the transmitted crest passes E3 at about 1.1 s; no K_R). `--flume long`
(input/ladder/breakwater_long.yaml): x = -2.6 to 1.6 m, end 2.2 s, so that the record holds E1's
reflection window (its crest + 0.6 to 1.6 s) and the whole passage of the transmitted wave at
E3, before anything comes back from either end wall (the left wall is 1.4 m behind the start's
crest, where eta is 1.6e-4 H). Both start at t = 0 from Grimshaw's third-order solitary wave
(H = 0.07 m) with its crest at x = -1.2 m: the same eta, u and v (v from continuity by Simpson's
rule) as cpm's `initial: {type: solitary}` (src/scene/initial_waves.cpp); a cell's alpha is its
wet fraction below eta, its velocity the wave's at min(y, h + eta), air at rest. Cells are
square at the given spacing; in the long flume they are twice as long in x behind x = -1.9 m
and beyond 0.9 m, where the wave is long and smooth (its tail, and the transmitted wave running
away).

`--flume full` (the paper's flume, input/solitary.yaml): x = -2.5 m (the paddle's home) to 4.0 m
(the end wall), water at rest, end 3.6 s (past E1's reflection window). The left wall is a piston
that follows cpm's Goring law (src/scene/goring.cpp: KdV law, H = 0.07 m, h = 0.14 m, from t = 0,
stroke 0.2286 m), given as a table of its displacement every millisecond. The mesh moves
(dynamicMotionSolverFvMesh, displacementInterpolation between two face zones made by topoSet: the
paddle, and the internal faces at x = -0.9 m, at rest): a point between them moves in x by the
linear interpolation of the two, the mesh beyond -0.9 m not at all, so the gauges and the block
stay on a fixed mesh. The paddle's column is meshed with cells twice as long in x, the flume
beyond 0.9 m four times, where only the transmitted wave runs away (it comes back from the end
wall after the record ends); square cells from -0.9 to 0.9 m. `--run` moves the mesh only until
1.4 s (the paddle stops at 1.370 s) and goes on from there on a static mesh, which reads the moved
points: the same flow at a sixth of the cost per step. (A Laplacian mesh motion with the bed and
top sliding in the paddle's column went unstable within 0.35 s in the air where they meet the
fixed part: session 55.) `--resume` writes nothing and continues a decomposed case from its
latest written time.

`--flume gentle` (input/ladder/breakwater_gentle.yaml, session 58): Grimshaw's H = 0.02 m on
h = 0.1 m, crest at x = 1.0 m, in a flume from 0 to 3.5 m, over a block 0.1 m wide and 0.05 m high
at x = 2.0 m; gauges E1 / E3 at 1.5 / 2.6 m; end 2.1 s; K_R's window 0.7-1.6 s after the E1 crest
(the cpm input's). Square cells everywhere. `--gauges NAME=X ...` adds gauges (any flume). The
case folder gets a flume.json (depth, gauges, window) that openfoam_gauges.py reads.

All (but `gentle`, above): walls no-slip; water 0.14 m deep, air above to y = 0.30 m (open top, total pressure 0); the
block 0.02 m wide and 0.10 m high at x = 0 is cut out of the mesh (no-slip). Water rho 1000,
nu 1e-6; air rho 1, nu 1.48e-5; no surface tension (cpm has none); gravity 9.81. Schemes as
interFoam's laminar damBreak tutorial (Euler, linearUpwind for U, vanLeer + MULES for alpha),
maxCo = maxAlphaCo = 0.25, PIMPLE with 3 pressure correctors and the momentum predictor. Gauges
E1 / E2 / E3 (x = -0.657 / 0.010 / 0.357 m): alpha along a vertical line (cellPoint
interpolation, four samples per cell) every 0.0025 s of simulated time, as cpm's gauges.
`--model kOmegaSST` runs the k-omega SST RANS model instead (k0 = 1e-5 m^2/s^2, omega0 = 10 1/s,
i.e. nu_t = nu at the start; wall functions). `--run` runs blockMesh's result through decomposePar
and `mpirun -n 2 interFoam -parallel` (decomposed in x into two halves of equal cell count)."""
import argparse
import json
import math
import os
import re
import subprocess

import numpy as np

H, h, g, X_CREST = 0.07, 0.14, 9.81, -1.2
# Column edges (left wall, ..., block faces, ..., end wall), cell lengths in spacings, end time [s],
# and whether the left wall is the paddle (else the Grimshaw start).
FLUMES = {"short": ([-1.9, 0.0, 0.02, 0.8], [1, 1, 1], 1.2, False),
          "long": ([-2.6, -1.9, 0.0, 0.02, 0.9, 1.6], [2, 1, 1, 1, 2], 2.2, False),
          "full": ([-2.5, -0.9, 0.0, 0.02, 0.9, 4.0], [2, 1, 1, 1, 4], 3.6, True),
          "gentle": ([0.0, 2.0, 2.1, 3.5], [1, 1, 1], 2.1, False)}
GAUGES = (("E1", -0.657), ("E2", 0.010), ("E3", 0.357))
BLOCK = (0.0, 0.02, 0.10)  # x of its seaward face, width, height [m]
WINDOW = (0.6, 1.6)  # K_R's reflection window [s] after the E1 crest (the cpm input's)
# The paper's wave and block (above) in all flumes but `gentle`: input/ladder/breakwater_gentle.yaml,
# Grimshaw's H = 0.02 m on h = 0.1 m (crest at x = 1.0 m) over a block 0.1 m wide and 0.05 m high
# at x = 2.0 m, E1 / E3 at x = 1.5 / 2.6 m, end wall at 3.5 m (session 58).
GENTLE = dict(H=0.02, h=0.1, X_CREST=1.0, GAUGES=(("E1", 1.5), ("E3", 2.6)), BLOCK=(2.0, 0.1, 0.05),
              WINDOW=(0.7, 1.6))


def geometry(flume):
    """The wave, gauges, block and reflection window of a flume (the module's globals in main)."""
    paper = dict(H=H, h=h, X_CREST=X_CREST, GAUGES=GAUGES, BLOCK=BLOCK, WINDOW=WINDOW)
    return {**paper, **(GENTLE if flume == "gentle" else {})}


def grimshaw():
    """eta(X), u(X, y), v(X, y) of Grimshaw's third-order solitary wave (cpm-numerics.md 7)."""
    e = H / h
    al = math.sqrt(0.75 * e) * (1 - 5 * e / 8 + 71 * e * e / 128)

    def eta(X):
        s = 1 / np.cosh(al * X / h)
        q = np.tanh(al * X / h)
        s2, q2 = s * s, q * q
        return h * (e * s2 - 0.75 * e * e * s2 * q2 + e ** 3 * (0.625 * s2 * q2 - 101 / 80 * s2 * s2 * q2))

    def u(X, y):
        s = 1 / np.cosh(al * X / h)
        s2 = s * s
        s4, s6, Y2 = s2 * s2, s2 * s2 * s2, (y / h) ** 2
        o2 = s2 / 4 - s4 + Y2 * (-1.5 * s2 + 2.25 * s4)
        o3 = (-19 / 40 * s2 - s4 / 5 + 1.2 * s6 + Y2 * (1.5 * s2 + 3.75 * s4 - 7.5 * s6)
              + Y2 * Y2 * (0.375 * s2 - 45 / 16 * s4 + 45 / 16 * s6))
        return math.sqrt(g * h) * (e * s2 + e * e * o2 + e ** 3 * o3)

    def v(X, y):
        n, dx = 32, 1e-4 * h
        dy, s = y / n, np.zeros_like(X)
        for k in range(n + 1):
            w = 1 if k in (0, n) else (4 if k % 2 else 2)
            s += w * (u(X + dx, k * dy) - u(X - dx, k * dy)) / (2 * dx)
        return -s * dy / 3

    return eta, u, v


class Case:
    """A block-structured 2D flume: columns between xs (cells of spacing * factor in x), rows
    [0, block height, ytop] (cells of spacing in y), the breakwater's column left out of the lower row."""

    def __init__(self, path, spacing, ytop, xs, factors, block=None):
        block = block or BLOCK  # (x of the seaward face, width, height)
        self.path, self.D, self.xs, self.ys = path, spacing, xs, [0.0, block[2], ytop]
        self.nx = [max(1, round((xs[i + 1] - xs[i]) / (spacing * f))) for i, f in enumerate(factors)]
        self.dx = [(xs[i + 1] - xs[i]) / n for i, n in enumerate(self.nx)]
        self.ny = [round((self.ys[j + 1] - self.ys[j]) / spacing) for j in range(2)]
        self.ib = xs.index(block[0])  # the breakwater's column
        cols = range(len(xs) - 1)
        self.blocks = [(i, 0) for i in cols if i != self.ib] + [(i, 1) for i in cols]
        for d in ("system", "constant", "0"):
            os.makedirs(os.path.join(path, d), exist_ok=True)

    def write(self, rel, cls, body):
        loc, obj = os.path.split(rel)
        head = f'FoamFile\n{{\n    version 2.0;\n    format ascii;\n    class {cls};\n    location "{loc}";\n    object {obj};\n}}\n'
        with open(os.path.join(self.path, rel), "w") as f:
            f.write(head + body)

    def vid(self, i, j, k):
        n = len(self.xs)
        return k * 3 * n + j * n + i

    def patches(self):
        """name -> (type, faces as vertex quads)."""
        v, ib, last = self.vid, self.ib, len(self.xs) - 1

        def side(i, j, flip):
            q = (v(i, j, 0), v(i, j, 1), v(i, j + 1, 1), v(i, j + 1, 0))
            return (q[0], q[3], q[2], q[1]) if flip else q

        def horiz(i, j, flip):
            q = (v(i, j, 0), v(i + 1, j, 0), v(i + 1, j, 1), v(i, j, 1))
            return (q[0], q[3], q[2], q[1]) if flip else q

        return {
            "leftWall": ("wall", [side(0, j, False) for j in (0, 1)]),
            "rightWall": ("wall", [side(last, j, True) for j in (0, 1)]),
            "lowerWall": ("wall", [horiz(i, 0, False) for i in range(last) if i != ib]),
            "block": ("wall", [side(ib, 0, False), horiz(ib, 1, True), side(ib + 1, 0, True)]),
            "atmosphere": ("patch", [horiz(i, 2, True) for i in range(last)]),
        }

    def block_mesh(self):
        v = self.vid
        verts = [(x, y, k * self.D) for k in (0, 1) for y in self.ys for x in self.xs]
        hexes = "".join(
            f"    hex ({v(i,j,0)} {v(i+1,j,0)} {v(i+1,j+1,0)} {v(i,j+1,0)} {v(i,j,1)} {v(i+1,j,1)} "
            f"{v(i+1,j+1,1)} {v(i,j+1,1)}) ({self.nx[i]} {self.ny[j]} 1) simpleGrading (1 1 1)\n"
            for i, j in self.blocks)
        bnd = "".join(f"    {name} {{ type {kind}; faces (\n"
                      + "".join("            (" + " ".join(map(str, q)) + ")\n" for q in quads) + "    ); }\n"
                      for name, (kind, quads) in self.patches().items())
        self.write("system/blockMeshDict", "dictionary",
                   "scale 1;\nvertices\n(\n" + "".join(f"    ({x:.6g} {y:.6g} {z:.6g})\n" for x, y, z in verts)
                   + ");\nblocks\n(\n" + hexes + ");\nedges ();\nboundary\n(\n" + bnd
                   + ");\ndefaultPatch { name frontAndBack; type empty; }\nmergePatchPairs ();\n")

    def cell_centres(self):
        """blockMesh numbers the cells block by block, x fastest."""
        cx, cy, cw = [], [], []
        for i, j in self.blocks:
            X, Y = np.meshgrid(self.xs[i] + (np.arange(self.nx[i]) + 0.5) * self.dx[i],
                               self.ys[j] + (np.arange(self.ny[j]) + 0.5) * self.D)
            cx.append(X.ravel())
            cy.append(Y.ravel())
            cw.append(np.full(X.size, self.dx[i]))
        return np.concatenate(cx), np.concatenate(cy), np.concatenate(cw)


def check_centres(path, cx, cy):
    """The cell order assumed above against OpenFOAM's own cell centres (writeCellCentres)."""
    subprocess.run(["postProcess", "-func", "writeCellCentres", "-time", "0"], cwd=path, check=True,
                   stdout=open(os.path.join(path, "log.cellCentres"), "w"))
    raw = open(os.path.join(path, "0", "C"), "rb").read()
    m = re.search(rb"internalField\s+nonuniform\s+List<vector>\s*(\d+)\s*\(", raw)
    if not m or int(m.group(1)) != len(cx):
        raise SystemExit(f"{path}: cell count of 0/C differs from the blocks' {len(cx)}")
    if re.search(rb"format\s+binary", raw[:m.start()]):  # the case writes binary (controlDict)
        vals = np.frombuffer(raw[m.end():m.end() + 24 * len(cx)], dtype="<f8").reshape(-1, 3)
    else:
        vals = np.array(re.findall(rb"\(([-0-9.e+]+) ([-0-9.e+]+) [-0-9.e+]+\)", raw[m.end():]), dtype=float)
    if not (np.allclose(vals[:len(cx), 0], cx, atol=1e-9) and np.allclose(vals[:len(cx), 1], cy, atol=1e-9)):
        raise SystemExit(f"{path}: OpenFOAM's cell order is not the one assumed")
    for f in ("C", "Cx", "Cy", "Cz"):
        if os.path.exists(os.path.join(path, "0", f)):
            os.remove(os.path.join(path, "0", f))


def paddle_duration():
    """[s] the paddle's motion (goring.cpp): 2 / (k c) (acosh(1 / sqrt(0.002)) + H / h)."""
    k, c = math.sqrt(3 * H / (4 * h ** 3)), math.sqrt(g * (h + H))
    return 2 / (k * c) * (math.acosh(1 / math.sqrt(0.002)) + H / h)


# The full flume's mesh is static from the first write time (every 0.1 s) after the paddle stops.
STATIC_FROM = math.ceil(paddle_duration() / 0.1 - 1e-9) * 0.1
MOVING = " correctPhi yes; moveMeshOuterCorrectors no; checkMeshCourantNo no;"  # PIMPLE, moving mesh


def goring(t_end, dt=1e-3):
    """cpm's paddle (src/scene/goring.cpp, the KdV law from t = 0): times [s], displacements [m]."""
    k, c, kl = math.sqrt(3 * H / (4 * h ** 3)), math.sqrt(g * (h + H)), math.acosh(1 / math.sqrt(0.002))
    lam, amp, dur = kl / k, H / (k * h), paddle_duration()
    ts = np.arange(0.0, min(t_end, dur + 0.05) + dt / 2, dt)
    X = np.zeros_like(ts)
    for n, t in enumerate(ts):
        if t >= dur:
            X[n] = 2 * H / (k * h)  # the stroke
        elif t > 0:
            x = 0.0
            for _ in range(200):  # the contraction of goring.cpp
                xn = amp * (math.tanh(k * (c * t - x - lam)) + math.tanh(kl))
                if abs(xn - x) < 1e-15:
                    break
                x = xn
            X[n] = xn
    return ts, X


def paddle_motion(c, x_fixed):
    """The paddle as a moving mesh: displacementInterpolation between two face zones, the left
    wall (moving as cpm's paddle) and the internal faces at x_fixed (at rest); the points between
    move in x by the linear interpolation of the two, the points beyond x_fixed not at all."""
    ts, X = goring(10.0)
    os.makedirs(os.path.join(c.path, "constant", "tables"), exist_ok=True)
    c.write("constant/tables/paddle", "scalarVectorTable",
            f"{len(ts)}\n(\n" + "\n".join(f"({t:.4f} ({x:.9e} 0 0))" for t, x in zip(ts, X)) + "\n)\n")
    c.write("constant/tables/fixed", "scalarVectorTable", "2\n(\n(0 (0 0 0))\n(1000 (0 0 0))\n)\n")
    c.write("constant/dynamicMeshDict", "dictionary",
            "dynamicFvMesh dynamicMotionSolverFvMesh;\nsolver displacementInterpolation;\n"
            "displacementInterpolationCoeffs { interpolationTables ((paddleZone paddle) (fixedZone fixed)); }\n")
    e = 1e-3 * c.D
    c.write("system/topoSetDict", "dictionary", f"""actions
(
    {{ name paddleSet; type faceSet; action new; source patchToFace; patch leftWall; }}
    {{ name paddleZone; type faceZoneSet; action new; source setToFaceZone; faceSet paddleSet; }}
    {{ name fixedSet; type faceSet; action new; source boxToFace; box ({x_fixed - e:.9g} -1 -1) ({x_fixed + e:.9g} 1 1); }}
    {{ name fixedZone; type faceZoneSet; action new; source setToFaceZone; faceSet fixedSet; }}
);
""")
    subprocess.run(["topoSet"], cwd=c.path, check=True, stdout=open(os.path.join(c.path, "log.topoSet"), "w"))
    # displacementInterpolation reads a pointDisplacement field but does not use it.
    c.write("0/pointDisplacement", "pointVectorField", "dimensions [0 1 0 0 0 0 0];\ninternalField uniform (0 0 0);\n"
            + boundary("pointDisplacement", (0, 0), c.patches()))


def boundary(kind, rans, patches, paddle=False):
    """The boundaryField of one field: walls and the open top; with the paddle, the left wall moves."""
    rules = {
        "alpha": ("type zeroGradient;", "type inletOutlet; inletValue uniform 0; value uniform 0;"),
        "U": ("type noSlip;", "type pressureInletOutletVelocity; value uniform (0 0 0);"),
        "p_rgh": ("type fixedFluxPressure; value uniform 0;", "type totalPressure; p0 uniform 0;"),
        "k": (f"type kqRWallFunction; value uniform {rans[0]!r};",
              f"type inletOutlet; inletValue uniform {rans[0]!r}; value uniform {rans[0]!r};"),
        "omega": (f"type omegaWallFunction; value uniform {rans[1]!r};",
                  f"type inletOutlet; inletValue uniform {rans[1]!r}; value uniform {rans[1]!r};"),
        "nut": ("type nutkWallFunction; value uniform 0;", "type calculated; value uniform 0;"),
        "pointDisplacement": ("type calculated; value uniform (0 0 0);",) * 2,
    }[kind]
    out = {name: rules[0] if kind_ == "wall" else rules[1] for name, (kind_, _) in patches.items()}
    if paddle and kind == "U":
        out["leftWall"] = "type movingWallVelocity; value uniform (0 0 0);"
    return ("boundaryField\n{\n" + "".join(f"    {p} {{ {r} }}\n" for p, r in out.items())
            + "    frontAndBack { type empty; }\n}\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("case", help="case folder to write")
    ap.add_argument("spacing", type=float, help="cell size [m] (0.005, 0.0025, ...)")
    ap.add_argument("--flume", default="short", choices=sorted(FLUMES), help="short (default), long (the reflection window too), full (the paper's flume and paddle) or gentle (input/ladder/breakwater_gentle.yaml)")
    ap.add_argument("--end", type=float, help="end time [s] (default: short 1.2, long 2.2, full 3.6, gentle 2.1)")
    ap.add_argument("--model", default="laminar", choices=["laminar", "kOmegaSST"])
    ap.add_argument("--ytop", type=float, default=0.30, help="top of the air [m]")
    ap.add_argument("--max-co", type=float, default=0.25, help="maxCo and maxAlphaCo")
    ap.add_argument("--gauges", nargs="*", default=[], metavar="NAME=X", help="more gauges (x in m)")
    ap.add_argument("--run", action="store_true", help="decompose and run interFoam on 2 ranks")
    ap.add_argument("--resume", action="store_true",
                    help="write nothing: continue CASE's decomposed run from its latest time to the end")
    a = ap.parse_args()
    os.environ.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    xs, factors, end, paddle = FLUMES[a.flume]
    globals().update(geometry(a.flume))
    if a.gauges:  # more gauges, name=x (m)
        globals()["GAUGES"] = tuple(GAUGES) + tuple((g.split("=")[0], float(g.split("=")[1])) for g in a.gauges)
    a.end = end if a.end is None else a.end
    if a.resume:
        run(a.case, a.end, paddle, resume=True)
        return
    c = Case(a.case, a.spacing, a.ytop, xs, factors, BLOCK)
    # What openfoam_gauges.py needs to read the gauges as cpm's gauges part does.
    with open(os.path.join(a.case, "flume.json"), "w") as f:
        json.dump({"flume": a.flume, "h": h, "gauges": dict(GAUGES), "reflection_window": list(WINDOW)}, f)
    D = a.spacing
    patches = c.patches()
    c.block_mesh()
    npts = 4 * sum(c.ny)
    sets = "".join(f"            {n} {{ type uniform; axis y; start ({x} {D / 8:.6g} {D / 2:.6g}); "
                   f"end ({x} {a.ytop - D / 8:.6g} {D / 2:.6g}); nPoints {npts}; }}\n" for n, x in GAUGES)
    c.write("system/controlDict", "dictionary", f"""application interFoam;
startFrom startTime; startTime 0; stopAt endTime; endTime {a.end};
deltaT {0.1 * D:.3g}; writeControl adjustable; writeInterval 0.1; purgeWrite 0;
writeFormat binary; writePrecision 8; writeCompression off; timeFormat general; timePrecision 6;
runTimeModifiable no; adjustTimeStep yes; maxCo {a.max_co}; maxAlphaCo {a.max_co}; maxDeltaT 1;
functions
{{
    gauges
    {{
        type sets; libs ("libsampling.so");
        writeControl adjustableRunTime; writeInterval 0.0025;
        setFormat raw; interpolationScheme cellPoint; fields (alpha.water);
        sets
        (
{sets}        );
    }}
}}
""")
    c.write("system/fvSchemes", "dictionary", """ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes
{
    div(rhoPhi,U) Gauss linearUpwind grad(U);
    div(phi,alpha) Gauss vanLeer;
    div(phirb,alpha) Gauss linear;
    div(((rho*nuEff)*dev2(T(grad(U))))) Gauss linear;
    div(phi,k) Gauss upwind;
    div(phi,omega) Gauss upwind;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
wallDist { method meshWave; }
""")
    moving = MOVING if paddle else ""
    c.write("system/fvSolution", "dictionary", f"""solvers
{{
    "alpha.water.*" {{ nAlphaCorr 2; nAlphaSubCycles 1; cAlpha 1; MULESCorr yes; nLimiterIter 5;
                      solver smoothSolver; smoother symGaussSeidel; tolerance 1e-8; relTol 0; }}
    "pcorr.*" {{ solver GAMG; smoother DIC; tolerance 1e-5; relTol 0; }}
    p_rgh {{ solver GAMG; smoother DIC; tolerance 1e-7; relTol 0.01; }}
    p_rghFinal {{ $p_rgh; relTol 0; }}
    "(U|k|omega).*" {{ solver smoothSolver; smoother symGaussSeidel; tolerance 1e-7; relTol 0; }}
}}
PIMPLE {{ momentumPredictor yes; nOuterCorrectors 1; nCorrectors 3; nNonOrthogonalCorrectors 0;{moving} }}
relaxationFactors {{ equations {{ ".*" 1; }} }}
""")
    c.write("system/decomposeParDict", "dictionary",
            "numberOfSubdomains 2;\nmethod simple;\nsimpleCoeffs { n (2 1 1); delta 0.001; }\n")
    c.write("constant/transportProperties", "dictionary", """phases (water air);
water { transportModel Newtonian; nu 1e-06; rho 1000; }
air { transportModel Newtonian; nu 1.48e-05; rho 1; }
sigma 0;
""")
    if a.model == "laminar":
        c.write("constant/turbulenceProperties", "dictionary", "simulationType laminar;\n")
    else:
        c.write("constant/turbulenceProperties", "dictionary",
                f"simulationType RAS;\nRAS {{ RASModel {a.model}; turbulence on; printCoeffs on; }}\n")
    c.write("constant/g", "uniformDimensionedVectorField", f"dimensions [0 1 -2 0 0 0 0];\nvalue (0 {-g} 0);\n")
    subprocess.run(["blockMesh"], cwd=a.case, check=True, stdout=open(os.path.join(a.case, "log.blockMesh"), "w"))
    cx, cy, cw = c.cell_centres()
    check_centres(a.case, cx, cy)

    U = np.zeros((len(cx), 2))
    U = np.zeros((len(cx), 2))
    if paddle:  # still water; the paddle makes the wave
        alpha = np.clip((h - (cy - D / 2)) / D, 0.0, 1.0)
        paddle_motion(c, xs[1])
    else:
        eta, u, v = grimshaw()
        X = cx - X_CREST
        surface = h + eta(X)
        alpha = np.clip((surface - (cy - D / 2)) / D, 0.0, 1.0)
        wet = alpha > 0
        yw = np.minimum(cy, surface)[wet]
        U[wet, 0], U[wet, 1] = u(X[wet], yw), v(X[wet], yw)
    n = len(cx)
    rans = (1e-5, 10.0)
    c.write("0/alpha.water", "volScalarField", f"dimensions [0 0 0 0 0 0 0];\ninternalField nonuniform List<scalar> {n}\n(\n"
            + "\n".join(f"{x:.10g}" for x in alpha) + "\n);\n" + boundary("alpha", rans, patches, paddle))
    c.write("0/U", "volVectorField", f"dimensions [0 1 -1 0 0 0 0];\ninternalField nonuniform List<vector> {n}\n(\n"
            + "\n".join(f"({x:.10g} {y:.10g} 0)" for x, y in U) + "\n);\n" + boundary("U", rans, patches, paddle))
    c.write("0/p_rgh", "volScalarField", "dimensions [1 -1 -2 0 0 0 0];\ninternalField uniform 0;\n" + boundary("p_rgh", rans, patches, paddle))
    if a.model != "laminar":
        c.write("0/k", "volScalarField", f"dimensions [0 2 -2 0 0 0 0];\ninternalField uniform {rans[0]!r};\n" + boundary("k", rans, patches, paddle))
        c.write("0/omega", "volScalarField", f"dimensions [0 0 -1 0 0 0 0];\ninternalField uniform {rans[1]!r};\n" + boundary("omega", rans, patches, paddle))
        c.write("0/nut", "volScalarField", "dimensions [0 2 -1 0 0 0 0];\ninternalField uniform 0;\n" + boundary("nut", rans, patches, paddle))
    print(f"{a.case}: {a.flume} flume, {n} cells of {D} m (x: {' / '.join(f'{d:g}' for d in c.dx)} m), "
          f"water {np.sum(alpha * cw) * D:.6f} m^2 per m (still water {h * (xs[-1] - xs[0]) - BLOCK[1] * BLOCK[2]:.6f} m^2"
          f"{'' if paddle else ' and the wave'})")
    if a.run:
        subprocess.run(["decomposePar", "-force"], cwd=a.case, check=True, stdout=open(os.path.join(a.case, "log.decomposePar"), "w"))
        run(a.case, a.end, paddle)


def run(case, end, paddle, resume=False):
    """interFoam on 2 ranks to `end`. With the paddle, the mesh moves only until STATIC_FROM (the
    paddle is at rest from 1.370 s): the run stops there and goes on from that written time on a
    static mesh (staticFvMesh reads the moved points from the time folder), which is the same
    flow at a sixth of the cost per step. `resume`: go on from the latest written time."""
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    ctrl = os.path.join(case, "system", "controlDict")

    def stage(stop, static, log):
        text = open(ctrl).read()
        text = re.sub(r"endTime [0-9.eE+-]+;", f"endTime {stop:g};", text)
        if resume or static:
            text = text.replace("startFrom startTime;", "startFrom latestTime;")
        open(ctrl, "w").write(text)
        if static:  # interFoam's moving-mesh settings expect a moving mesh (Uf): off with them
            for rel, old, new in (("constant/dynamicMeshDict", r"dynamicFvMesh \w+;", "dynamicFvMesh staticFvMesh;"),
                                  ("system/fvSolution", re.escape(MOVING), "")):
                path = os.path.join(case, rel)
                text = open(path).read()
                open(path, "w").write(re.sub(old, new, text))
        subprocess.run(["mpirun", "-n", "2", "interFoam", "-parallel"], cwd=case, check=True, env=env,
                       stdout=open(os.path.join(case, log), "a" if resume else "w"), stderr=subprocess.STDOUT)

    if not paddle:
        stage(end, False, "log.interFoam")
        return
    times = [float(t) for t in os.listdir(os.path.join(case, "processor0")) if re.fullmatch(r"[0-9.eE+-]+", t)]
    latest = max(times) if times else 0.0
    if latest < STATIC_FROM - 1e-9:  # the paddle still moves
        stage(min(end, STATIC_FROM), False, "log.interFoam")
        if end <= STATIC_FROM + 1e-9:
            return
    stage(end, True, "log.interFoam.static")


if __name__ == "__main__":
    main()
