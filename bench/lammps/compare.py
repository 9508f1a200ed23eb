#!/usr/bin/env python3
"""Side by side: the 600-disk granular silo in LAMMPS (Debian's `lmp`, GRANULAR and PYTHON packages) and in
exitflow.

    python3 bench/lammps/compare.py [--exitflow build/exitflow] [--scene scenes/granular_silo.yaml]
                                    [--seeds 1-10] [--t-end SECONDS] [--keep DIR]

Needs `apt-get install --no-install-recommends lammps python3-lammps python3-numpy` (Debian 12): the
re-injection below runs as Python inside `lmp`, which embeds Debian's /usr/bin/python3.

For each seed both codes start from the SAME initial positions (exitflow's lattice filling for that seed,
written to a LAMMPS data file), use the same dt, N, geometry, contact law, feed and duration, on one
core, one after the other. The script prints, per seed, both flow rates Q over the same window with
their block errors (the same blocks as exitflow's summary.json), then the means over seeds with the
error of the mean from the seed scatter, the test |Q_LAMMPS - Q_exitflow| < 2 sqrt(e_L^2 + e_x^2), and
the throughputs (by loop wall clock and by CPU time of the child process: the machine may be shared),
best over all runs (every run does the same N x steps), and their ratio.

Parameter mapping (exitflow, sim/include/exitflow/laws/spring_dashpot.hpp  ->  LAMMPS gran/hooke/history):
  F_n = k_n delta - m_ij gamma_n v_n        LAMMPS: F_n = Kn delta - meff gamma_n v_n, meff = mi mj/(mi+mj)
                                            (mi against a wall). For the Hookean styles Kn, Kt are in
                                            force/distance (N/m in `units si`) and gamma_n, gamma_t in 1/time,
                                            so Kn = k_n, gamma_n = gamma_n directly (no 2D/3D or radius factor).
  F_t = -k_t xi - m_ij gamma_t v_t,         LAMMPS: Ft = -(Kt shear + meff gamma_t vt), Kt = k_t; gamma_t = 0
        |k_t xi| <= mu max(0, F_n)          given explicitly (NULL would mean gamma_n/2), dampflag = 0
                                            (no tangential damping), xmu = mu. LAMMPS caps |Ft| at
                                            xmu |F_n| (absolute value): differs from ours only while the
                                            dashpot makes F_n < 0 just before separation.
  mass m = rho pi r^2 (2D, kg/m^2)          `set type 1 mass` explicitly (read_data would use a 3D volume)
  moment of inertia m r^2 / 2               fix nve/sphere disc (velocity Verlet, as our `verlet`)
  drive: F = -m g y - m (g/v0) v            fix gravity g vector 0 -1 0, fix viscous m g / v0 (monodisperse)
  skin 0.5 r_min, rebuild on skin/2         neighbor skin bin, neigh_modify delay 0 every 1 check yes
  walls (segments, r_w = 0)                 side walls: fix wall/gran xplane; the floor beside the exit and
                                            the lid (removed at settle_time): thin blocks, fix wall/gran/region
                                            with `side out` (their corners act like our segment ends)
  feed (sim/src/bunker.cpp reinject):       box non-periodic in y (boundary f f p), reaching
    a particle below y = -remove_depth      `margin` m below -remove_depth; fix python/invoke every
    is placed at rest at a random free      `every` steps (end_of_step) runs feed(): the same band, up to
    spot of the band [reinject_y + r,       8 tries of a spot free of every particle above -remove_depth
    height - pitch - r] (8 tries, else      (and of those just placed), then x, v, omega zeroed and f, torque
    retried next step)                      set to their values at rest (-m g, 0) for the first half kick
  exits: first crossing of y = 0 (down),    feed() logs (t, id, x) of every particle below y = 0 not yet
    flag cleared on re-injection            logged since its last re-injection; t = step * dt
  Q: exits in [w0, w1) / (w1 - w0),         computed here from both codes' exit logs with the same
    block error over measure.blocks         function (flow_rate below, a copy of sim/src/measure.cpp's)
Known, small differences (they change the trajectory, not the cost): LAMMPS puts the contact lever arm at
the full radius (ours at r - delta/2, the middle of the overlap), and projects the 3D shear vector onto
the tangent plane (ours rotates a 2D scalar exactly). The feed runs every `every` steps instead of every
step: a re-injection waits up to that many steps (the particle falls a few cm further below the exit), an
exit is logged up to that many steps late (16 ms at every = 50; the window is 40 s), and the re-injection
draws from another random stream. The feed is Python: its time is part of LAMMPS's (about 3 % at every =
50, 9 % at every = 10), and the script prints it. A particle below the exit still falls and may touch
another one there (exitflow parks it at -remove_depth: no contacts); none of this changes the flow above
the exit. Until the feed was matched, LAMMPS's box was periodic in y and a particle re-entered at the top
at the same x, straight above the exit, with its velocity: that topped up the column over the exit and
gave Q = 32.0/s against exitflow's 24.9/s (issue 14).
"""
import argparse
import json
import math
import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time

import yaml


def run_timed(cmd, **kw):
    """Run a child process; return (completed, wall seconds, CPU seconds of the child)."""
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True, **kw)
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed ({p.returncode}):\n{p.stdout[-3000:]}\n{p.stderr[-3000:]}")
    return p, wall, (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)


def flow_rate(times, t0, t1, blocks):
    """Q = exits in [t0, t1) / (t1 - t0) and its block error: sim/src/measure.cpp flow_rate, line for line."""
    count = [0] * blocks
    length = (t1 - t0) / blocks
    inside = [t for t in times if t0 <= t < t1]
    for t in inside:
        count[min(blocks - 1, int((t - t0) / length))] += 1
    q = len(inside) / (t1 - t0)
    sum2 = sum((c / length - q) ** 2 for c in count)
    return q, math.sqrt(sum2 / (blocks - 1) / blocks) if blocks > 1 else 0.0


def mean_and_error(values):
    """Mean over seeds and the error of the mean from their scatter (0 for one seed)."""
    m = sum(values) / len(values)
    if len(values) < 2:
        return m, 0.0
    return m, math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1) / len(values))


# Runs inside lmp (fix python/invoke, end_of_step). Debian's embedded Python: /usr/bin/python3.
FEED = r"""
import time

import numpy as np
from lammps import lammps
from lammps.constants import LAMMPS_DOUBLE_2D, LAMMPS_INT, LAMMPS_INT64

rng = np.random.default_rng(SEED)
logged = np.zeros(N + 1, dtype=bool)  # by atom id: below y = 0 and logged since its last re-injection
lmp = None
failed = 0
seconds = 0.0  # spent in feed(), reported so the throughput can be read with and without it


def feed(ptr):
    global lmp, failed, seconds
    t_in = time.perf_counter()
    if lmp is None:  # one wrapper for the whole run (building one costs more than a step)
        lmp = lammps(ptr=ptr)
    # Types given, not detected: each detection is one more call through ctypes.
    nlocal = lmp.extract_global("nlocal", LAMMPS_INT)
    step = lmp.extract_global("ntimestep", LAMMPS_INT64)
    ids = lmp.numpy.extract_atom("id", LAMMPS_INT, nelem=nlocal)
    x = lmp.numpy.extract_atom("x", LAMMPS_DOUBLE_2D, nelem=nlocal, dim=3)
    y = x[:, 1].copy()
    new = np.flatnonzero((y < 0) & ~logged[ids])
    if new.size:
        logged[ids[new]] = True
        with open("exits.csv", "a") as f:
            f.writelines(f"{step * DT!r},{ids[i]},{x[i, 0]!r}\n" for i in new)
    parked = np.flatnonzero(y < -DEPTH)
    if parked.size:
        v = lmp.numpy.extract_atom("v", LAMMPS_DOUBLE_2D, nelem=nlocal, dim=3)
        omega = lmp.numpy.extract_atom("omega", LAMMPS_DOUBLE_2D, nelem=nlocal, dim=3)
        force = lmp.numpy.extract_atom("f", LAMMPS_DOUBLE_2D, nelem=nlocal, dim=3)
        torque = lmp.numpy.extract_atom("torque", LAMMPS_DOUBLE_2D, nelem=nlocal, dim=3)
        active = y >= -DEPTH  # exitflow tests against active particles only (parked ones are out)
        for i in parked:
            for attempt in range(8):
                cx = -HW + R + (2 * HW - 2 * R) * rng.random()
                cy = Y0 + R + BAND * rng.random()
                d2 = (x[active, 0] - cx) ** 2 + (x[active, 1] - cy) ** 2
                if d2.size and d2.min() < (2 * R) ** 2:
                    continue
                x[i] = (cx, cy, 0.0)
                v[i] = omega[i] = torque[i] = 0.0
                force[i] = (0.0, -MASS * G, 0.0)  # at rest, touching nothing: gravity only (first half kick)
                active[i] = True
                logged[ids[i]] = False
                break
            else:
                failed += 1
    seconds += time.perf_counter() - t_in
    if step + EVERY > STEPS:  # the last call
        open("feed.json", "w").write(f'{{"seconds": {seconds!r}, "failed": {failed}}}')
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exitflow", default="build/exitflow")
    ap.add_argument("--lmp", default="lmp")
    ap.add_argument("--scene", default="scenes/granular_silo.yaml")
    ap.add_argument("--seeds", default="1-10", help="seeds, e.g. 1-10 or 1,4,7: one run of each code per seed")
    ap.add_argument("--every", type=int, default=50, help="LAMMPS feed (re-injection, exit log) every N steps")
    ap.add_argument("--t-end", type=float, default=0.0, help="simulated seconds (0: the scene's full run)")
    ap.add_argument("--keep", default="", help="keep the LAMMPS inputs, logs and exit logs in this directory")
    a = ap.parse_args()
    seeds = [k for part in a.seeds.split(",") for k in
             (range(int(part.split("-")[0]), int(part.split("-")[1]) + 1) if "-" in part else [int(part)])]
    if shutil.which(a.lmp) is None:
        sys.exit(f"{a.lmp} not found: install Debian's `lammps` and `python3-lammps` packages")
    work = a.keep or tempfile.mkdtemp(prefix="exitflow_lammps_")
    os.makedirs(work, exist_ok=True)

    # The resolved scene (every key) and dt, as exitflow sees it.
    show = subprocess.run([a.exitflow, "show", a.scene], capture_output=True, text=True, check=True).stdout
    p = yaml.safe_load(show)
    dt = float(re.search(r"dt ([0-9.e+-]+) s", show).group(1))
    dt = p["integration"]["dt"] or dt
    c, pp, bp, dr, me = p["contact"], p["particles"], p["bunker"], p["driving"], p["measure"]
    assert p["model"] == "granular" and pp["aspect_ratio"] == 1 and not pp["diameter_max"], "disk silo only"
    assert bp["hopper_angle"] == 0 and p["integration"]["scheme"] == "verlet" and not c["clamp_normal"]
    assert c["mu_wall"] < 0 or c["mu_wall"] == c["mu"], "one mu for particles and walls"
    assert bp["reinject"], "steady discharge only"
    settle = bp["settle_time"]
    t_end = a.t_end or settle + me["transient"] + me["window"]
    w0 = min(settle + me["transient"], settle + 0.5 * (t_end - settle))  # a short run: its second half
    w1 = min(w0 + me["window"], t_end)
    blocks = me["blocks"]
    steps = math.ceil(t_end / dt - 1e-9)
    steps_settle = math.ceil(settle / dt - 1e-9)
    r = 0.5 * pp["diameter"]
    mass = pp["density"] * math.pi * r * r
    skin = 0.5 * r  # sim/src/world.cpp skin_for
    hw, he, H = 0.5 * bp["width"], 0.5 * bp["exit_width"], bp["height"]
    depth = bp["remove_depth"]
    margin = 5.0  # m of box below -remove_depth: a particle waiting for a free spot falls there, not out
    # The re-injection band, as sim/src/bunker.cpp fill_lattice and reinject compute it (disks only).
    pitch = 1.05 * 2.0 * r
    cols = math.floor(bp["width"] / pitch)
    fill_top = math.ceil(pp["count"] / cols) * pitch
    reinject_y = bp["reinject_height"] if bp["reinject_height"] > 0 else fill_top + pitch
    band = max(0.0, H - pitch - reinject_y - 2 * r)
    law = f"{c['k_n']} {c['k_t']} {c['gamma_n']} {c['gamma_t']} {c['mu']} 0"
    thin = 1e-3

    # Debian's lmp embeds /usr's libpython, which takes its prefix from the first python3 on PATH: a pyenv
    # or venv python3 ahead of /usr/bin (as when this script runs under one) would give it a library
    # without Debian's numpy and lammps modules.
    lmp_env = dict(os.environ, PATH="/usr/bin:" + os.environ.get("PATH", ""))
    results = []  # per seed: dict of both codes' Q and timings
    for seed in seeds:
        sd = os.path.join(work, f"seed{seed}")
        os.makedirs(sd, exist_ok=True)
        # Initial positions: exitflow's filling for this seed (snapshot after its first step, at rest).
        init = os.path.join(sd, "init")
        subprocess.run([a.exitflow, "run", a.scene, "--out", init, "--quiet", "--seed", str(seed), "--set",
                        f"integration.t_end={dt}", "--set", "measure.snapshot_times=[0.0]"],
                       capture_output=True, check=True)
        rows = [l.split(",") for l in open(os.path.join(init, "snapshot_0.csv")).read().split("\n")[1:] if l]
        n = len(rows)
        with open(os.path.join(sd, "silo.data"), "w") as f:
            f.write(f"exitflow {a.scene} seed {seed}\n\n{n} atoms\n1 atom types\n\n{-hw - 0.5} {hw + 0.5} xlo xhi\n"
                    f"{-depth - margin} {H + 1} ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n")
            for k, row in enumerate(rows):
                f.write(f"{k + 1} 1 {2 * float(row[5])} {pp['density']} {row[2]} {row[3]} 0.0\n")
        consts = (f"SEED = {seed}\nN = {n}\nDT = {dt!r}\nDEPTH = {depth!r}\nHW = {hw!r}\nR = {r!r}\n"
                  f"Y0 = {reinject_y!r}\nBAND = {band!r}\nMASS = {mass!r}\nG = {dr['g']!r}\nEVERY = {a.every}\n"
                  f"STEPS = {steps}\n")
        open(os.path.join(sd, "feed.py"), "w").write(consts + FEED)
        for old in ("exits.csv", "feed.json"):  # feed() appends to the one, writes the other at its end
            if os.path.exists(os.path.join(sd, old)):
                os.remove(os.path.join(sd, old))
        inp = f"""# Generated by bench/lammps/compare.py from {a.scene}, seed {seed}: see the mapping in that script.
units si
dimension 2
boundary f f p
atom_style sphere
comm_modify vel yes
read_data silo.data
set type 1 mass {mass!r}
pair_style gran/hooke/history {law}
pair_coeff * *
neighbor {skin} bin
neigh_modify delay 0 every 1 check yes
timestep {dt!r}
fix integrate all nve/sphere disc
fix 2d all enforce2d
fix gravity all gravity {dr['g']} vector 0 -1 0
fix drag all viscous {mass * dr['g'] / dr['v0']!r}
fix sides all wall/gran hooke/history {law} xplane {-hw} {hw}
region floorL block {-hw - 1} {-he} {-thin} 0 INF INF side out
region floorR block {he} {hw + 1} {-thin} 0 INF INF side out
region lid block {-he} {he} {-thin} 0 INF INF side out
fix floorL all wall/gran/region hooke/history {law} region floorL
fix floorR all wall/gran/region hooke/history {law} region floorR
fix lid all wall/gran/region hooke/history {law} region lid
python feed file feed.py
fix feed all python/invoke {a.every} end_of_step feed
thermo_style custom step time atoms ke
thermo 10000
run {steps_settle}
unfix lid
run {steps - steps_settle}
"""
        open(os.path.join(sd, "in.silo"), "w").write(inp)
        _, _, l_cpu = run_timed([a.lmp, "-in", "in.silo", "-log", "log.lammps", "-screen", "none"], cwd=sd,
                                env=lmp_env)
        log = open(os.path.join(sd, "log.lammps")).read()
        l_loop = sum(float(x) for x in re.findall(r"Loop time of ([0-9.e+-]+) on", log))
        fed = json.load(open(os.path.join(sd, "feed.json")))
        l_builds = sum(int(x) for x in re.findall(r"Neighbor list builds = ([0-9]+)", log))
        l_times = [float(l.split(",")[0]) for l in open(os.path.join(sd, "exits.csv"))]
        assert re.search(rf"^\s*{steps}\s", log, re.M), "LAMMPS did not reach the last step"

        out = os.path.join(sd, "exitflow")
        _, _, e_cpu = run_timed([a.exitflow, "run", a.scene, "--out", out, "--quiet", "--seed", str(seed),
                                 "--set", f"integration.t_end={t_end!r}",
                                 "--set", f"measure.transient={w0 - settle!r}",
                                 "--set", f"measure.window={w1 - w0!r}"])
        s = json.load(open(os.path.join(out, "summary.json")))
        assert s["steps"] == steps and s["particles"] == n, (s["steps"], steps, s["particles"], n)
        e_times = [float(l.split(",")[0]) for l in open(os.path.join(out, "exits.csv")).read().split("\n")[1:] if l]
        qe, ee = flow_rate(e_times, w0, w1, blocks)
        assert abs(qe - s["flow_rate"]) < 1e-9, (qe, s["flow_rate"])  # the same count as exitflow's own
        ql, el = flow_rate(l_times, w0, w1, blocks)
        results.append(dict(seed=seed, ql=ql, el=el, qe=qe, ee=ee, l_loop=l_loop, l_cpu=l_cpu,
                            l_feed=fed["seconds"], l_failed=fed["failed"], e_wall=s["wall_seconds"],
                            e_cpu=e_cpu, stages=s["stage_seconds"], l_builds=l_builds,
                            e_builds=s["neighbour_rebuilds"]))
        print(f"seed {seed}: Q LAMMPS {ql:.3f} +- {el:.2f}, exitflow {qe:.3f} +- {ee:.2f} 1/s (block errors); "
              f"CPU {l_cpu:.1f} s and {e_cpu:.1f} s", flush=True)

    ps = n * steps  # particle-steps of every run, both codes
    print(f"\nscene {a.scene}: N = {n}, dt = {dt:.6g} s, {steps} steps ({t_end:g} s), window [{w0:g}, {w1:g}] s, "
          f"{blocks} blocks, seeds {','.join(map(str, seeds))}, LAMMPS feed every {a.every} steps")
    ql, el = mean_and_error([x["ql"] for x in results])
    qe, ee = mean_and_error([x["qe"] for x in results])
    if len(results) < 2:  # one seed: its block errors
        el, ee = results[0]["el"], results[0]["ee"]
    z = (ql - qe) / math.hypot(el, ee) if el or ee else float("inf")
    agree = abs(z) < 2
    print(f"Q LAMMPS {ql:.3f} +- {el:.3f}, exitflow {qe:.3f} +- {ee:.3f} 1/s "
          f"({'error of the mean over seeds' if len(results) > 1 else 'block errors'}); "
          f"difference {ql - qe:+.3f} = {z:+.2f} sigma: {'agree' if agree else 'DISAGREE'} (test |z| < 2)")
    best = lambda key: min(x[key] for x in results)
    print(f"{'':12} {'M ps/s (loop/run wall)':>24} {'M ps/s (process CPU)':>22}   (best of {len(results)} runs)")
    print(f"{'LAMMPS':12} {ps / best('l_loop') / 1e6:>24.2f} {ps / best('l_cpu') / 1e6:>22.2f}")
    print(f"{'exitflow':12} {ps / best('e_wall') / 1e6:>24.2f} {ps / best('e_cpu') / 1e6:>22.2f}")
    print(f"{'ratio':12} {best('l_loop') / best('e_wall'):>24.2f} {best('l_cpu') / best('e_cpu'):>22.2f}"
          + ("" if agree else "   (flow rates disagree: the runs are not the same work)"))
    l = min(results, key=lambda x: x["l_loop"])
    print(f"LAMMPS's feed (Python, counted in its times above): {l['l_feed']:.2f} s of its {l['l_loop']:.2f} s loop "
          f"in the fastest run ({100 * l['l_feed'] / l['l_loop']:.1f} %); "
          f"without it {ps / (l['l_loop'] - l['l_feed']) / 1e6:.2f} M ps/s. Re-injections that found no free spot "
          f"(retried {a.every} steps later): {sum(x['l_failed'] for x in results)}")
    print(f"neighbour list builds per run (mean): LAMMPS {sum(x['l_builds'] for x in results) / len(results):.0f}, "
          f"exitflow {sum(x['e_builds'] for x in results) / len(results):.0f}")
    e = min(results, key=lambda x: x["e_cpu"])
    print(f"exitflow stage seconds (fastest run): {json.dumps({k: round(v, 3) for k, v in e['stages'].items()})}")
    print(f"(Files in {work})")
    if not a.keep:
        shutil.rmtree(work)


if __name__ == "__main__":
    main()
