"""The movies in the paper: paper/generated/movies_vars.tex (render time per frame, sizes, the size of a
60 s movie) and movies_figure.tex (a figure of the posters and a table of every movie), from the JSON
that exitflow-render --stats writes beside each movie (figures/out/movies/<name>.json).

    movies_tex.py --profile P --vars V.tex --figure F.tex figures/out/movies/*.json
"""

import argparse
import json
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # workflow/: the pipeline package
from pipeline.tex import esc, f, macro, write  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--profile", required=True)
    ap.add_argument("--vars", required=True)
    ap.add_argument("--figure", required=True)
    ap.add_argument("stats", nargs="+")
    a = ap.parse_args()

    movies = []
    for path in a.stats:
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
        macro("MovieProfile", esc(a.profile)),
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
    write(a.vars, f"% written by workflow/scripts/movies_tex.py from {len(movies)} exitflow-render --stats files\n"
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
    write(a.figure, "".join(fig))


if __name__ == "__main__":
    main()
