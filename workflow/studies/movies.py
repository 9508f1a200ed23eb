"""Movies of the flow (issue 12), as one study (workflow/studies/__init__.py): paper/sections/movies.tex, the
README's first picture.

    runs      one short run per movie with frames every 1/fps s: data/runs/movies/<name>/ (frames/, and
              frames.pvd for ParaView for the movies in movies.paraview)
    render    exitflow-render (render/, built in its own tree {build.dir}-render by workflow/rules/build.smk, so
              that an edit of render/ reruns the movies only): figures/out/movies/<name>.{mp4,gif,png} and
              <name>.json (frames, ms per frame, sizes)
    paper     paper/generated/movies_vars.tex (render time per frame, sizes, the size of a 60 s movie) and
              movies_figure.tex (a figure of the posters and a table of every movie)

The movies: every variant of the table1 experiment in movies.table1 (its scene, its first exit width, the
config's defaults and the variant's set, as in workflow/pipeline/sweeps.py, without its force and snapshot
times and fields) and, with movies.helbing, Helbing's room at desired speed v0 (the helbing block's scene and
set, driving.g = v0 / tau). Config: the `movies:` block (config/schema.yaml).
"""

import json
import os
import statistics
import subprocess

from pipeline import sweeps
from pipeline.config import binaries
from pipeline.runs import Run, fmt
from pipeline.tex import esc, f, macro, write
from studies import helbing

BLOCK = "movies"
LISTED = False  # paper/paper.tex inputs sections/movies.tex after the results
KINDS = {"mp4": "mp4", "gif": "gif", "poster": "png", "stats": "json"}


def movies(config):
    """name -> (scene file, ordered dict of --set overrides) of every movie run."""
    mv, table1 = config[BLOCK], config["table1"]["experiment"]
    runs = {}
    kind, width = sweeps.widths(sweeps.experiment(config, table1))[0]
    for v in mv["table1"]:
        sets = sweeps.overrides(config, table1, v, kind, width)
        sets.update({"measure.force_times": [], "measure.snapshot_times": [], "measure.fields": "none"})
        runs[v] = (sweeps.scene_of(config, table1, v), sets)
    if mv.get("helbing"):
        v0 = mv["helbing"]["v0"]
        runs[f"helbing-v0-{fmt(v0)}"] = (config["helbing"]["scene"], helbing.sets(config["helbing"], v0))
    for name, (scene, sets) in runs.items():
        # the run ends 1 s more than `duration` after the exit opens (settle + transient + window): the movie
        # starts 0.5 s before the first exit, which can take a while (Helbing's crowd walks about 1.7 s to the door)
        sets.update({"measure.transient": 0.0, "measure.window": float(mv["duration"]) + 1.0,
                     "measure.frame_interval": 1.0 / float(mv["fps"]),
                     "measure.frame_formats": ["csv", "vtk"] if name in mv["paraview"] else ["csv"]})
    unknown = set(mv["paraview"]) - set(runs)
    if unknown:
        raise ValueError(f"movies.paraview: {sorted(unknown)} are not movies of this config ({sorted(runs)})")
    return runs


def outputs(config):
    out = {f"{k}_{name}": f"figures/out/movies/{name}.{ext}" for name in movies(config) for k, ext in KINDS.items()}
    return {**out, "vars": "paper/generated/movies_vars.tex", "figure": "paper/generated/movies_figure.tex"}


def runs(config):
    return [(f"data/runs/movies/{name}", Run(scene, sets, config[BLOCK]["seed"]))
            for name, (scene, sets) in movies(config).items()]


def inputs(config):
    return {"render": binaries(config)["render"]}


def figures(config):
    return {}


def render(tool, mv, name, run_dir, out):
    """One movie: exitflow-render of the run's frames (its output into the rule's log)."""
    cmd = [tool, run_dir, "--mp4", getattr(out, f"mp4_{name}"), "--gif", getattr(out, f"gif_{name}"), "--poster", getattr(out, f"poster_{name}"),
           "--stats", getattr(out, f"stats_{name}"), "--start", "exit", "--duration", fmt(mv["duration"]), "--fps", fmt(mv["fps"]),
           "--size", str(mv["size"]), "--color", mv["color"], "--poster-at", fmt(mv["poster"]),
           "--gif-frames", str(mv["gif"]["frames"]), "--gif-size", str(mv["gif"]["size"]),
           "--gif-fps", fmt(mv["gif"]["fps"]), "--title", name]
    r = subprocess.run(cmd, capture_output=True, text=True)
    print(r.stdout + r.stderr)
    if r.returncode != 0:
        raise SystemExit(f"movies: {' '.join(cmd)} failed ({r.returncode})")


def analyse(config, inputs, out):
    names = list(movies(config))
    for name, summary in zip(names, inputs.summaries):
        render(inputs.render, config[BLOCK], name, os.path.dirname(summary), out)
    write_tex(config["profile"], [getattr(out, f"stats_{n}") for n in names], out.vars, out.figure)


def write_tex(profile, stats, vars_tex, figure_tex):
    movies = []
    for path in stats:
        with open(path) as fh:
            s = json.load(fh)
        s["name"] = os.path.splitext(os.path.basename(path))[0]
        s["poster"] = os.path.splitext(path)[0] + ".png"
        # bytes per second of movie, times 60: the size of a one-minute movie of the same flow
        s["mb_per_minute"] = s["mp4_bytes"] / s["mp4_seconds"] * 60 / 1e6
        movies.append(s)

    mean = lambda key: statistics.fmean(m[key] for m in movies)  # noqa: E731
    out = [
        macro("MovieCount", len(movies)),
        macro("MovieProfile", esc(profile)),
        macro("MovieFps", "%g" % movies[0]["fps"]),
        macro("MovieSeconds", f(mean("mp4_seconds"))),
        macro("MovieFrames", round(mean("frames"))),
        macro("MovieReadMs", f(mean("read_ms_per_frame"), 2)),
        macro("MovieDrawMs", f(mean("draw_ms_per_frame"), 2)),
        macro("MovieFrameMs", f(mean("mp4_ms_per_frame"), 2)),
        macro("MovieMaxFrameMs", f(max(m["mp4_ms_per_frame"] for m in movies), 2)),
        macro("MovieMeanKB", f(mean("mp4_bytes") / 1e3)),
        macro("MovieMinuteMB", f(mean("mb_per_minute"), 2)),
        macro("MovieMaxMinuteMB", f(max(m["mb_per_minute"] for m in movies), 2)),
        macro("MovieGifKB", f(mean("gif_bytes") / 1e3)),
        macro("MovieGifFrames", movies[0]["gif_frames"]),
    ]
    write(vars_tex, f"% written by workflow/studies/movies.py from {len(movies)} exitflow-render --stats files\n"
          + "".join(m + "\n" for m in out))

    # The posters side by side (figures/out/ is the paper's graphicspath), then one row per movie.
    width = min(0.32, 0.98 / len(movies))
    fig = ["\\begin{figure}[htbp]\n\\centering\n"]
    for m in movies:
        rel = os.path.relpath(m["poster"], "figures/out")
        stem, ext = os.path.splitext(rel)
        # braces around the name: its dots (granular-1.1) are not an extension
        fig.append(
            f"\\begin{{minipage}}[b]{{{width:.3f}\\linewidth}}\\centering"
            f"\\includegraphics[width=\\linewidth]{{{{{stem}}}{ext}}}\\\\"
            f"\\small\\texttt{{{esc(m['name'])}}}, $t={f(m['poster_time'])}$~s\\end{{minipage}}\\hfill\n"
        )
    fig.append(
        "\\caption{One frame of each movie (\\texttt{figures/out/movies/*.png}; the MP4 and GIF beside it). "
        "Colour: " + ("speed" if movies[0]["color"] == "speed" else "sum of the contact-force magnitudes")
        + " (pale: 0, dark red: the top of the scale); black lines: contact forces between the centres, "
        "width proportional to the force; red: the exit.}\\label{fig:movies}\n\\end{figure}\n"
    )
    fig.append(
        "\\begin{table}[htbp]\n\\centering\\small\n"
        "\\caption{The movies: frames, pixels, render time per frame (drawing; drawing and encoding), "
        "MP4 and GIF sizes, and the MP4 size of a 60~s movie at the same rate.}\\label{tab:movies}\n"
        "\\begin{tabular}{@{}lrrrrrrr@{}}\n\\toprule\n"
        "& & & \\multicolumn{2}{c}{ms per frame} & \\multicolumn{2}{c}{kB} & MB \\\\ \\cmidrule(lr){4-5} \\cmidrule(lr){6-7}\n"
        "movie & frames & pixels & draw & draw+encode & MP4 & GIF & 60 s\\\\\n\\midrule\n"
    )
    for m in movies:
        fig.append(
            f"\\texttt{{{esc(m['name'])}}} & {m['frames']} & {m['width']}$\\times${m['height']} & "
            f"{f(m['draw_ms_per_frame'], 2)} & {f(m['mp4_ms_per_frame'], 2)} & {f(m['mp4_bytes'] / 1e3)} & "
            f"{f(m['gif_bytes'] / 1e3)} & {f(m['mb_per_minute'], 2)}\\\\\n"
        )
    fig.append("\\bottomrule\n\\end{tabular}\n\\end{table}\n")
    write(figure_tex, "".join(fig))

