#!/usr/bin/env python3
"""Data for Fig. 1: the particles of one snapshot as outlines and the contact forces as lines.

    fig1.py --snapshot K --shapes S.dat --forces F.dat --walls W.dat --info I.gp RUN/summary.json

shapes: one closed outline per particle (a stadium: a segment of half-length h at angle theta swept
        by a disk of radius r), blank-line separated, columns x y.
forces: one line per contact, from the centre of particle i to the centre of particle j (for a
        wall contact, to the contact point), columns x y dx dy f class, where class = 0..7 grows
        linearly with f / f_max (the figure draws class c with a line width growing with c).
walls:  x1 y1 dx dy of every wall segment.
info:   gnuplot assignments (title text, force scale) loaded by figures/fig1.gp.
"""

import argparse
import csv
import math
import os

import yaml

CLASSES = 8


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--snapshot", type=int, default=0)
    for k in ("shapes", "forces", "walls", "info"):
        ap.add_argument("--" + k, required=True)
    ap.add_argument("summary")
    a = ap.parse_args()
    run = os.path.dirname(a.summary)
    snap = os.path.join(run, f"snapshot_{a.snapshot}.csv")
    if not os.path.exists(snap):
        raise SystemExit(f"fig1.py: {snap} missing: set measure.snapshot_times for this run")
    with open(snap, newline="") as f:
        parts = list(csv.DictReader(f))
    with open(os.path.join(run, f"snapshot_{a.snapshot}_contacts.csv"), newline="") as f:
        contacts = list(csv.DictReader(f))
    with open(os.path.join(run, "scene.yaml")) as f:
        scene = yaml.safe_load(f) or {}

    pos = {}
    with open(a.shapes, "w") as out:
        for p in parts:
            x, y, th = float(p["x"]), float(p["y"]), float(p["theta"])
            r, h = float(p["r"]), float(p["half_length"])
            pos[int(p["id"])] = (x, y)
            ux, uy = math.cos(th), math.sin(th)
            pts = []
            for end, a0 in ((1, th - math.pi / 2), (-1, th + math.pi / 2)):
                cx, cy = x + end * h * ux, y + end * h * uy
                for i in range(13):
                    ang = a0 + math.pi * i / 12
                    pts.append((cx + r * math.cos(ang), cy + r * math.sin(ang)))
            pts.append(pts[0])
            out.write("\n".join(f"{px:.4f} {py:.4f}" for px, py in pts) + "\n\n")

    fmax = max((float(c["f"]) for c in contacts), default=0.0)
    with open(a.forces, "w") as out:
        for c in contacts:
            i, j, fval = int(c["i"]), int(c["j"]), float(c["f"])
            if i not in pos:
                continue
            x1, y1 = pos[i]
            x2, y2 = pos[j] if j >= 0 and j in pos else (float(c["cx"]), float(c["cy"]))
            cls = min(CLASSES - 1, int(CLASSES * fval / fmax)) if fmax > 0 else 0
            out.write(f"{x1:.4f} {y1:.4f} {x2 - x1:.4f} {y2 - y1:.4f} {fval:.4g} {cls}\n")

    with open(os.path.join(run, "walls.csv"), newline="") as f:
        walls = list(csv.DictReader(f))
    with open(a.walls, "w") as out:
        for wl in walls:
            x1, y1, x2, y2 = (float(wl[k]) for k in ("x1", "y1", "x2", "y2"))
            out.write(f"{x1:.4f} {y1:.4f} {x2 - x1:.4f} {y2 - y1:.4f}\n")

    t = float(parts[0]["t"]) if parts else float("nan")
    model = scene.get("model", "?")
    aspect = (scene.get("particles") or {}).get("aspect_ratio", "?")
    width = (scene.get("bunker") or {}).get("exit_width", "?")
    with open(a.info, "w") as out:
        out.write(f'fig1title = "{model} model, aspect ratio {aspect}, exit width {width} m, '
                  f't = {t:g} s: {len(parts)} particles, {len(contacts)} contacts"\n')
        out.write(f'fig1fmax = {fmax:.6g}\n')
        out.write(f'fig1classes = {CLASSES}\n')


if __name__ == "__main__":
    main()
