#!/usr/bin/env python3
"""Regenerates the benchmark report of the Gaussian sphere sampling approximation.

    python3 benchmark/run_benchmarks.py --mode quick   # under 10 minutes on 2 cores
    python3 benchmark/run_benchmarks.py --mode full    # everything, into benchmark/
    python3 benchmark/run_benchmarks.py --mode smoke   # the harness on one small mesh (ctest)

It builds nothing: run scripts/setup.sh (or cmake --build build) first. It runs
the programs of benchmark/Gaussian_sphere_sampling/ and writes, into the
output folder (benchmark/ in full mode, build/benchmark_<mode>/ otherwise):

    RESULTS.md        the tables, the machine, the date and the commit
    results/*.csv     the raw figures, one row per measured run
    plots/*.png       error against vertex count, time against input size,
                      the paper's Figures 8, 9 and 10 (gnuplot)
    pictures/*.png    a few approximations beside their input (f3d, full mode)

RESULTS.md opens with the ratios the project's targets are stated in, all
measured in the same run: folds, inverted faces and validity of every
method's outputs; our call and first iteration against meshopt_simplify and
Garland-Heckbert; time per face from 0.3M to 4.8M faces and peak memory over
the input mesh alone; Parallel_tag against Sequential_tag; the error-driven
mode (when approximation_quality is built with GSS_BENCH_ERROR_DRIVEN) against
meshopt_simplify and Garland-Heckbert; the paper's Figure 8 over five seeds.
On the subdivided bunnies each method is timed three times, in turn with the
others, at its median (approximation_quality --timing-runs).

Exit codes: 0 done, 1 usage or a failed check of the harness, 2 a program or
an input is missing. Benchmarks are not tests: nothing here judges a time.
"""

import argparse
import collections
import csv
import datetime
import math
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

METHODS = ["ours", "vsa", "gh", "lt", "meshopt", "openmesh"]
PEERS = METHODS[1:]
METHOD_NAMES = {
    "ours": "ours (Gaussian sphere sampling)",
    "vsa": "CGAL VSA",
    "gh": "CGAL edge collapse, Garland-Heckbert",
    "lt": "CGAL edge collapse, Lindstrom-Turk",
    "meshopt": "meshoptimizer meshopt_simplify",
    "openmesh": "OpenMesh decimater, ModQuadric",
}
# gnuplot colours, one per method, the same in every plot.
COLOURS = {"ours": "#d62728", "vsa": "#1f77b4", "gh": "#2ca02c", "lt": "#9467bd",
           "meshopt": "#ff7f0e", "openmesh": "#8c564b"}

# The paper's Figure 8: vertex counts at levels 3, 2 and 1.
PAPER_FIGURE_8 = {"triceratops": {3: 1650, 2: 820, 1: 202}, "fandisk": {3: 146, 2: 69, 1: 42}}

ALL_MESHES = ["fandisk", "triceratops", "bunny00", "armadillo", "lion", "elephant", "camel",
              "ChineseDragon-10kv", "knot1", "mech-holes-shark", "elephant-with-holes"]


# A Loop-subdivided input: the methods beside ours and their levels; ours
# alone at ours_levels (the scaling series), with Parallel_tag at
# parallel_levels, and in the error-driven mode at targets against
# target_methods.
Scaled = collections.namedtuple("Scaled", "mesh steps methods levels ours_levels parallel_levels targets target_methods")

# The error-driven mode, when the programs are built with it: ours by
# target_number_of_vertices at our paper-mode counts (L1 ...) and at
# percentages of the input's vertices, by max_error (percent of the
# diagonal), and in paper mode without flip_edges.
Error_driven = collections.namedtuple("Error_driven", "targets max_errors no_flip_levels methods")
ERROR_DRIVEN = Error_driven(["L1", "L2", "L3", "L4", "1%", "3%", "10%"], ["0.3", "1"], [1, 2, 3, 4], "gh,meshopt")


class Mode:
    def __init__(self, meshes, levels, paper_meshes, deviations, vsa_tries, scaled, process_meshes,
                 programs, pictures, seeds, error_driven, methods=None, timing_runs=1):
        self.meshes = meshes                  # CGAL's meshes, every method at every level
        self.levels = levels
        self.paper_meshes = paper_meshes      # Figures 8 (over the seeds), 9 and 10 on these
        self.deviations = deviations          # ours by max_normal_deviation
        self.vsa_tries = vsa_tries
        self.scaled = scaled                  # Scaled inputs
        self.process_meshes = process_meshes  # whole-process runs at level 2, and a process that only reads
        self.programs = programs              # the classification and scaling programs too
        self.pictures = pictures
        self.seeds = seeds                    # further random seeds of ours on the paper meshes (Figure 8)
        self.error_driven = error_driven      # on self.meshes, when the build has the mode
        self.methods = methods                # the peers of the levels study (None: all of them)
        self.timing_runs = timing_runs        # on self.meshes; the scaled inputs take TIMING_RUNS


# The 1.2 million face bunny of the time summary and the parallel run.
BIG = "bunny00_x2"
# The large meshes' methods are timed this many times, in turn, at the median
# (approximation_quality --timing-runs): meshoptimizer on BIG to 1 % took 0.97
# to 1.20 s in four report runs, and 1.2 to 2.0 s alone, on the shared
# machines measured.
TIMING_RUNS = 3
# The scaling series: bunny00 Loop-subdivided 1, 2 and 3 times (0.3, 1.2, 4.8 million faces).
SCALING = ["bunny00_x1", "bunny00_x2", "bunny00_x3"]
FIGURE_8_LEVELS = [1, 2, 3]

MODES = {
    "smoke": Mode(["fandisk"], [2], [], [], 3, [], ["fandisk"], False, False, [],
                  Error_driven(["L2", "1%"], ["1"], [2], "gh,meshopt"), timing_runs=2),
    # The scaling series (ours and meshoptimizer only) and its peak memory
    # are in quick mode too: they are the linear-time targets' measures.
    "quick": Mode(["fandisk", "triceratops"], [1, 2, 3, 4], ["fandisk", "triceratops"], [10], 4,
                  [Scaled("bunny00", 1, "meshopt", "2,3", "", "", "", ""),
                   Scaled("bunny00", 2, "meshopt", "2,3", "", "3", "1%", "meshopt"),
                   Scaled("bunny00", 3, "meshopt", "2,3", "", "", "", "")],
                  ["fandisk", "triceratops"] + SCALING, False, False, [1, 2, 3, 4], ERROR_DRIVEN),
    "full": Mode(ALL_MESHES, [1, 2, 3, 4], ["fandisk", "triceratops"], [5, 10, 20, 30], 10,
                 [Scaled("bunny00", 1, "vsa,gh,lt,meshopt,openmesh", "2,3", "", "", "", ""),
                  Scaled("bunny00", 2, "gh,lt,meshopt,openmesh", "2,3", "", "3", "1%", "meshopt"),
                  Scaled("bunny00", 3, "gh,lt,meshopt,openmesh", "2", "3", "", "", "")],
                 ALL_MESHES + SCALING, True, True, [1, 2, 3, 4], ERROR_DRIVEN),
    # The error-driven mode on all of CGAL's meshes against meshoptimizer and
    # Garland-Heckbert, the accuracy targets' measure, in minutes instead of
    # the full mode's hour: the targets of levels 2 and 3 and 1, 3 and 10 %
    # of the input's vertices; the levels study (which gives the counts of
    # levels 2 and 3) with meshoptimizer only.
    "error-driven": Mode(ALL_MESHES, [2, 3], [], [], 1, [], [], False, False, [],
                         Error_driven(["L2", "L3", "1%", "3%", "10%"], [], [], "gh,meshopt"), methods=["meshopt"]),
}


def fail(message, code=1):
    print("error: " + message, file=sys.stderr)
    sys.exit(code)


def run(command, **kwargs):
    print("+ " + " ".join(command), file=sys.stderr, flush=True)
    return subprocess.run(command, check=True, **kwargs)


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(row, key):
    try:
        return float(row[key])
    except (KeyError, ValueError):
        return -1.0


def fixed(x, digits):
    return "-" if x is None or x < 0 else f"{x:.{digits}f}"


def gauss_triangles(level):
    return 8 * 4 ** level


# --------------------------------------------------------------------- runs

def capabilities(args):
    """What the build measures: {"error_driven": bool, "tbb": bool}."""
    done = subprocess.run([os.path.join(args.bin, "approximation_quality"), "capabilities"], stdout=subprocess.PIPE,
                          text=True)
    fields = dict(item.split("=", 1) for item in done.stdout.split() if "=" in item)
    if done.returncode != 0 or set(fields) != {"error_driven", "tbb"}:
        fail("approximation_quality does not say what it measures (`capabilities`): an older build?", 2)
    return {key: value == "1" for key, value in fields.items()}


def measure_meshes(args, mode, can, out, work):
    """approximation_quality measure on every mesh; the rows of all of them."""
    quality = os.path.join(args.bin, "approximation_quality")
    inputs = []  # (name, path, extra options)
    for name in mode.meshes:
        extra = []
        if name in mode.paper_meshes:
            extra += ["--ours-levels", "0,5,6", "--iteration-series", "2,3"]
            if mode.seeds:
                extra += ["--seeds", ",".join(str(s) for s in mode.seeds),
                          "--seed-levels", ",".join(str(l) for l in FIGURE_8_LEVELS)]
        if mode.deviations:
            extra += ["--deviations", ",".join(str(d) for d in mode.deviations)]
        if can["error_driven"]:
            e = mode.error_driven
            extra += ["--targets", ",".join(e.targets), "--max-errors", ",".join(e.max_errors),
                      "--no-flip-levels", ",".join(str(l) for l in e.no_flip_levels), "--target-methods", e.methods]
        inputs.append((name, os.path.join(args.data, name + ".off"), extra))
    for sc in mode.scaled:
        path = os.path.join(work, f"{sc.mesh}_x{sc.steps}.off")
        run([quality, "subdivide", "--input", os.path.join(args.data, sc.mesh + ".off"), "--steps", str(sc.steps),
             "--output", path])
        extra = ["--methods", sc.methods, "--levels", sc.levels, "--timing-runs", str(TIMING_RUNS)]
        if sc.ours_levels:
            extra += ["--ours-levels", sc.ours_levels]
        if sc.parallel_levels and can["tbb"]:
            extra += ["--parallel-levels", sc.parallel_levels]
        if sc.targets and can["error_driven"]:
            extra += ["--targets", sc.targets, "--target-methods", sc.target_methods]
        inputs.append((f"{sc.mesh}_x{sc.steps}", path, extra))
    for name, path, _ in inputs:
        if not os.path.isfile(path):
            fail(f"missing input mesh {path}", 2)

    rows, failures = [], []
    os.makedirs(os.path.join(work, "outputs"), exist_ok=True)
    for name, path, extra in inputs:
        csv_path = os.path.join(out, "results", f"quality_{name}.csv")
        command = [quality, "measure", "--input", path, "--name", name, "--csv", csv_path,
                   "--vsa-tries", str(mode.vsa_tries), "--outputs", os.path.join(work, "outputs")]
        if "--levels" not in extra:
            command += ["--levels", ",".join(str(l) for l in mode.levels)]
            if mode.timing_runs > 1:
                command += ["--timing-runs", str(mode.timing_runs)]
            if mode.methods is not None:
                command += ["--methods", ",".join(mode.methods)]
        try:
            run(command + extra)
        except subprocess.CalledProcessError as e:
            # The rows written before the failure are kept; the others are missing, and said so.
            failures.append(f"{name}: `approximation_quality measure` ended with {describe_exit(e.returncode)}")
        if os.path.isfile(csv_path):
            rows += read_csv(csv_path)
    return rows, {name: path for name, path, _ in inputs}, failures


def describe_exit(code):
    return f"signal {-code}" if code < 0 else f"exit code {code}"


def process_runs(args, mode, rows, paths, work):
    """In a process of its own, each: ours at every level, the peers at level 2. Whole-process seconds, peak memory."""
    quality = os.path.join(args.bin, "approximation_quality")
    result = []
    for name in mode.process_meshes:
        chosen = [r for r in rows if r["mesh"] == name and r["study"] == "levels" and number(r, "vertices") > 0
                  and (r["setting"] == "2" or (r["method"] == "ours" and int(r["setting"]) in mode.levels))]
        for r in chosen:
            method = r["method"]
            command = [quality, "run", method, "--input", paths[name],
                       "--output", os.path.join(work, f"process_{name}_{method}.off")]
            if method == "ours":
                command += ["--level", r["setting"]]
            else:
                command += ["--target", r["target_vertices"]]
            if method in ("vsa", "meshopt"):
                command += ["--parameter", r["parameter"]]
            print("+ " + " ".join(command), file=sys.stderr, flush=True)
            start = time.perf_counter()
            done = subprocess.run(command, stdout=subprocess.PIPE, text=True)
            seconds = time.perf_counter() - start
            fields = dict(item.split("=", 1) for item in done.stdout.split() if "=" in item)
            result.append({"mesh": name, "input_faces": r["input_faces"], "method": method, "level": r["setting"],
                           "exit_code": done.returncode, "vertices": fields.get("vertices", ""),
                           "algorithm_seconds": fields.get("seconds", ""),
                           "algorithm_cpu_seconds": fields.get("cpu_seconds", ""),
                           "process_seconds": f"{seconds:.4f}", "peak_mib": fields.get("peak_mib", ""),
                           "call_peak_mib": fields.get("call_peak_mib", ""), "mesh_mib": ""})
        # The input mesh alone: a process that only reads it.
        command = [quality, "read", "--input", paths[name]]
        print("+ " + " ".join(command), file=sys.stderr, flush=True)
        start = time.perf_counter()
        done = subprocess.run(command, stdout=subprocess.PIPE, text=True)
        seconds = time.perf_counter() - start
        fields = dict(item.split("=", 1) for item in done.stdout.split() if "=" in item)
        mesh_mib = ""
        if "rss_after_mib" in fields:
            mesh_mib = f"{float(fields['rss_after_mib']) - float(fields['rss_before_mib']):.1f}"
        result.append({"mesh": name, "input_faces": fields.get("faces", ""), "method": "read", "level": "",
                       "exit_code": done.returncode, "vertices": fields.get("vertices", ""), "algorithm_seconds": "",
                       "algorithm_cpu_seconds": "", "process_seconds": f"{seconds:.4f}",
                       "peak_mib": fields.get("peak_mib", ""), "call_peak_mib": "", "mesh_mib": mesh_mib})
    return result


def write_csv(path, rows):
    if not rows:
        return
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        writer.writeheader()
        writer.writerows(rows)


def other_programs(args, out, failures):
    """The classification throughput and scaling programs, each with its own report."""
    reports = []
    # The scaling program's 4.8 million face bunny is left out (--quick): the
    # measures above have it already.
    for program, options in (("classification_throughput", []), ("approximation_scaling", ["--quick"])):
        path = os.path.join(out, "results", program + ".md")
        try:
            run([os.path.join(args.bin, program), "--output", path] + options, stdout=subprocess.DEVNULL)
            reports.append((program, path))
        except subprocess.CalledProcessError as e:
            failures.append(f"`{program}` ended with {describe_exit(e.returncode)}")
    return reports


# -------------------------------------------------------------------- plots

def gnuplot(script, work):
    path = os.path.join(work, "plot.gp")
    with open(path, "w") as f:
        f.write(script)
    run(["gnuplot", path])


def data_file(work, name, points):
    path = os.path.join(work, name + ".dat")
    with open(path, "w") as f:
        for p in points:
            f.write(" ".join(str(x) for x in p) + "\n")
    return path


def plot_header(png, width, height):
    return (f"set terminal pngcairo size {width},{height} font 'sans,10'\nset output '{png}'\n"
            "set termoption noenhanced\nset grid\nset key top right font 'sans,8'\n")


def level_rows(rows):
    return [r for r in rows if r["study"] == "levels" and number(r, "hausdorff_pct") >= 0]


def plot_error_against_vertices(rows, key, label, png, work):
    meshes = list(dict.fromkeys(r["mesh"] for r in level_rows(rows)))
    columns = min(4, len(meshes))
    lines = (len(meshes) + columns - 1) // columns
    script = plot_header(png, 420 * columns, 320 * lines)
    script += f"set multiplot layout {lines},{columns}\nset logscale xy\nset key bottom left\n"
    script += f"set xlabel 'output vertices'\nset ylabel '{label}'\n"
    for mesh in meshes:
        plots = []
        for method in METHODS:
            points = sorted((number(r, "vertices"), number(r, key)) for r in level_rows(rows)
                            if r["mesh"] == mesh and r["method"] == method and number(r, key) > 0)
            if points:
                path = data_file(work, f"ev_{key}_{mesh}_{method}", points)
                plots.append(f"'{path}' with linespoints lc rgb '{COLOURS[method]}' pt 7 ps 0.6 title '{method}'")
        script += f"set title '{mesh}'\nplot " + ", ".join(plots) + "\n"
    script += "unset multiplot\n"
    gnuplot(script, work)


def plot_time_against_size(rows, processes, png, work):
    script = plot_header(png, 1260, 420)
    script += "set multiplot layout 1,3\nset logscale xy\nset xlabel 'input faces'\nset key top left font 'sans,8'\n"
    level_2 = [p for p in processes if p["level"] == "2"]
    panels = [("algorithm seconds (level 2 vertex count)", [(number(r, "input_faces"), number(r, "seconds"), r["method"])
                                                            for r in level_rows(rows) if r["setting"] == "2"]),
              ("whole-process seconds", [(float(p["input_faces"]), float(p["process_seconds"]), p["method"])
                                         for p in level_2 if p["exit_code"] == 0]),
              ("peak resident MiB", [(float(p["input_faces"]), float(p["peak_mib"]), p["method"])
                                     for p in level_2 if p["exit_code"] == 0 and p["peak_mib"]])]
    for title, points in panels:
        plots = []
        for method in METHODS:
            mine = sorted((x, y) for x, y, m in points if m == method and y > 0)
            if mine:
                path = data_file(work, f"ts_{len(plots)}_{title[:4]}_{method}", mine)
                plots.append(f"'{path}' with linespoints lc rgb '{COLOURS[method]}' pt 7 ps 0.6 title '{method}'")
        if plots:
            script += f"set title '{title}'\nset ylabel '{title}'\nplot " + ", ".join(plots) + "\n"
    script += "unset multiplot\n"
    gnuplot(script, work)


def ours(rows, mesh, study):
    return [r for r in rows if r["mesh"] == mesh and r["method"] == "ours" and r["study"] == study
            and number(r, "hausdorff_pct") >= 0]


def plot_paper_figures(rows, mode, plots, work):
    """Figures 8, 9 and 10 of the paper, from our runs of ours."""
    made = []
    meshes = [m for m in ("triceratops", "fandisk") if m in mode.paper_meshes]
    if not meshes:
        return made
    # Figure 8: vertex count and error against the level, beside the paper's counts.
    png = os.path.join(plots, "figure8_level.png")
    script = plot_header(png, 900, 400) + "set multiplot layout 1,2\nset xlabel 'level'\nset xtics 1\nset key top left\n"
    for mesh in meshes:
        mine = sorted((int(r["setting"]), number(r, "vertices"), number(r, "hausdorff_pct"))
                      for r in ours(rows, mesh, "levels") if 1 <= int(r["setting"]) <= 3)
        paper = sorted(PAPER_FIGURE_8[mesh].items())
        a = data_file(work, f"f8_{mesh}", mine)
        b = data_file(work, f"f8p_{mesh}", paper)
        script += (f"set title '{mesh}'\nset ylabel 'output vertices'\nset y2label 'Hausdorff, % of diagonal'\n"
                   "set ytics nomirror\nset y2tics\n"
                   f"plot '{a}' using 1:2 with linespoints pt 7 lc rgb '#d62728' title 'ours: vertices', "
                   f"'{b}' using 1:2 with linespoints pt 5 lc rgb '#555555' title 'paper: vertices', "
                   f"'{a}' using 1:3 axes x1y2 with linespoints pt 9 dt 2 lc rgb '#1f77b4' title 'ours: Hausdorff'\n")
    gnuplot(script + "unset multiplot\n", work)
    made.append(png)
    # Figure 9: error against the number of Gauss sphere samples (triangles).
    png = os.path.join(plots, "figure9_samples.png")
    script = plot_header(png, 640, 420) + ("set logscale xy\nset xlabel 'Gauss sphere triangles (8 x 4^level)'\n"
                                           "set ylabel 'distance to the input, % of diagonal'\n")
    curves = []
    for mesh, colour in zip(meshes, ("#d62728", "#1f77b4")):
        points = sorted((gauss_triangles(int(r["setting"])), number(r, "hausdorff_pct"), number(r, "mean_pct"))
                        for r in ours(rows, mesh, "levels"))
        path = data_file(work, f"f9_{mesh}", points)
        curves += [f"'{path}' using 1:2 with linespoints pt 7 lc rgb '{colour}' title '{mesh}: Hausdorff'",
                   f"'{path}' using 1:3 with linespoints pt 6 dt 2 lc rgb '{colour}' title '{mesh}: mean'"]
    gnuplot(script + "plot " + ", ".join(curves) + "\n", work)
    made.append(png)
    # Figure 10: error and vertex count against the iteration.
    png = os.path.join(plots, "figure10_iterations.png")
    script = plot_header(png, 900, 440) + "set multiplot layout 1,2\nset xlabel 'iterations'\nset key below\n"
    for mesh in meshes:
        curves = []
        for level, colour in (("2", "#d62728"), ("3", "#1f77b4")):
            points = sorted((int(r["iterations"]), number(r, "vertices"), number(r, "hausdorff_pct"))
                            for r in ours(rows, mesh, "iterations") if r["note"] == f"level {level}")
            if points:
                path = data_file(work, f"f10_{mesh}_{level}", points)
                curves += [f"'{path}' using 1:2 with linespoints pt 7 lc rgb '{colour}' title 'L{level}: vertices'",
                           f"'{path}' using 1:3 axes x1y2 with linespoints pt 6 dt 2 lc rgb '{colour}' "
                           f"title 'L{level}: Hausdorff'"]
        script += (f"set title '{mesh}'\nset logscale x\nset logscale y\nset ylabel 'output vertices'\n"
                   "set y2label 'Hausdorff, % of diagonal'\nset ytics nomirror\nset y2tics\nplot "
                   + ", ".join(curves) + "\n")
    gnuplot(script + "unset multiplot\n", work)
    made.append(png)
    return made


def render_pictures(rows, paths, out, work):
    """The input beside ours, GH and VSA at level 2 (f3d under xvfb), when f3d is there."""
    made = []
    if not (shutil.which("f3d") and shutil.which("xvfb-run") and shutil.which("convert")):
        return made
    os.makedirs(os.path.join(out, "pictures"), exist_ok=True)
    for mesh in ("fandisk", "triceratops", "bunny00"):
        if mesh not in paths:
            continue
        files = [paths[mesh]] + [os.path.join(work, "outputs", f"{mesh}_{m}_L2.off") for m in ("ours", "gh", "vsa")]
        tiles = []
        for i, f in enumerate(files):
            if not os.path.isfile(f):
                break
            tile = os.path.join(work, f"tile_{mesh}_{i}.png")
            subprocess.run(["xvfb-run", "-a", "f3d", "--output=" + tile, "--resolution=400,320",
                            "--camera-azimuth-angle=30", "--camera-elevation-angle=20", "--edges", "-y", f],
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            tiles.append(tile)
        if len(tiles) == len(files) and all(os.path.isfile(t) for t in tiles):
            png = os.path.join(out, "pictures", f"{mesh}_level2.png")
            run(["convert"] + tiles + ["+append", png])
            made.append(png)
    return made


# ------------------------------------------------------------------- report

def git(*arguments):
    done = subprocess.run(["git", "-C", ROOT] + list(arguments), stdout=subprocess.PIPE,
                          stderr=subprocess.DEVNULL, text=True)
    return done.stdout.strip()


def measured_commit():
    """The commit measured, and whether the measured code (library, benchmark) differs from it."""
    commit = git("rev-parse", "--short", "HEAD") or "unknown"
    if git("status", "--porcelain", "--untracked-files=no", "--", "include", "benchmark/Gaussian_sphere_sampling",
           "benchmark/run_benchmarks.py"):
        commit += " (with uncommitted changes to the measured code)"
    return commit


def machine_lines(mode_name, started, minutes, load_before, commit):
    def first(path, key):
        try:
            with open(path) as f:
                for line in f:
                    if line.startswith(key):
                        return line.split(":", 1)[1].strip()
        except OSError:
            pass
        return "unknown"

    def version(package):
        done = subprocess.run(["dpkg-query", "-W", "-f=${Version}", package], stdout=subprocess.PIPE,
                              stderr=subprocess.DEVNULL, text=True)
        return done.stdout or "unknown"

    memory = float(first("/proc/meminfo", "MemTotal").split()[0]) / 1024 / 1024
    with open("/proc/loadavg") as f:
        load_after = " / ".join(f.read().split()[:3])
    return [f"- Mode: `{mode_name}`; date: {started:%Y-%m-%d %H:%M} UTC; whole run {minutes:.1f} min",
            f"- Commit: {commit}",
            f"- Machine: {first('/proc/cpuinfo', 'model name')}, {os.cpu_count()} hardware threads, "
            f"{memory:.1f} GiB; {platform.system()} {platform.release()}",
            f"- Load average (1 / 5 / 15 min): {load_before} before, {load_after} after; the machine is shared, "
            "so times are compared as ratios measured in the same run",
            f"- Packages: CGAL {version('libcgal-dev')}, meshoptimizer {version('libmeshoptimizer-dev')}, "
            f"OpenMesh {version('libopenmesh-dev')}, Eigen {version('libeigen3-dev')}, g++ {version('g++')}"]


def table(header, alignments, body):
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join(alignments) + "|"]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in body]
    return "\n".join(lines)


# The Hausdorff distances are computed to 1e-4 of the diagonal: closer than
# this, two results are a tie.
HAUSDORFF_ACCURACY_PCT = 0.01


def comparable(ours_row, peer_row):
    """Whether a peer's output is compared with ours: measured, and within 3 % of our vertex count."""
    a, b = number(ours_row, "vertices"), number(peer_row, "vertices")
    return number(peer_row, "hausdorff_pct") > 0 and a > 0 and abs(b - a) <= 0.03 * a


def pairs(rows, study, keep=lambda r: True):
    """The measured rows of a study by (mesh, setting), then by method."""
    by_pair = {}
    for r in rows:
        if r["study"] == study and number(r, "hausdorff_pct") >= 0 and keep(r):
            by_pair.setdefault((r["mesh"], r["setting"]), {})[r["method"]] = r
    return by_pair


class Comparison:
    """Ours against one peer over the pairs where both are measured at the same size."""

    def __init__(self, by_pair, peer):
        self.hausdorff, self.mean, self.seconds, self.cpu = [], [], [], []
        self.wins = self.ties = self.left_out = 0
        for pair in by_pair.values():
            if "ours" not in pair or peer not in pair:
                continue
            a, b = pair["ours"], pair[peer]
            if not comparable(a, b):
                self.left_out += 1
                continue
            ha, hb = number(a, "hausdorff_pct"), number(b, "hausdorff_pct")
            self.hausdorff.append(ha / hb)
            if abs(ha - hb) <= HAUSDORFF_ACCURACY_PCT:
                self.ties += 1
            elif ha < hb:
                self.wins += 1
            if number(b, "mean_pct") > 0:
                self.mean.append(number(a, "mean_pct") / number(b, "mean_pct"))
            if number(b, "seconds") > 0:
                self.seconds.append(number(a, "seconds") / number(b, "seconds"))
            if number(b, "cpu_seconds") > 0:
                self.cpu.append(number(a, "cpu_seconds") / number(b, "cpu_seconds"))

    @property
    def losses(self):
        return len(self.hausdorff) - self.wins - self.ties


def median(values, digits=2):
    return fixed(statistics.median(values), digits) if values else "-"


def summary_table(rows):
    """Per peer, over the mesh/level pairs where both are measured at the same size: ratios of ours to the peer."""
    body = []
    by_pair = pairs(rows, "levels")
    for peer in PEERS:
        c = Comparison(by_pair, peer)
        if c.hausdorff:
            body.append([METHOD_NAMES[peer], len(c.hausdorff), c.left_out, c.wins, c.ties, c.losses,
                         median(c.hausdorff), f"{min(c.hausdorff):.2f} to {max(c.hausdorff):.2f}", median(c.mean),
                         median(c.seconds), median(c.cpu)])
    return table(["peer", "pairs compared", "left out", "ours lower", "tie", "peer lower",
                  "Hausdorff ours / peer: median", "range", "mean distance ours / peer: median",
                  "seconds ours / peer: median", "CPU seconds: median"],
                 [":---", "---:", "---:", "---:", "---:", "---:", "---:", "---:", "---:", "---:", "---:"], body)


def quality_tables(rows):
    out = []
    for mesh in dict.fromkeys(r["mesh"] for r in rows):
        mine = [r for r in rows if r["mesh"] == mesh and r["study"] == "levels"]
        if not mine:
            continue
        first = mine[0]
        out.append(f"### {mesh} ({first['input_vertices']} vertices, {first['input_faces']} faces)\n")
        body = []
        for r in sorted(mine, key=lambda r: (int(r["setting"]), METHODS.index(r["method"]))):
            note = r["note"]
            if r["output"] != "mesh":
                note = (note + "; " if note else "") + r["output"]
            if r["method"] in ("ours", "vsa") and r["valid"] == "0":
                note = (note + "; " if note else "") + "the function returned false"
            body.append([r["setting"], r["method"], r["vertices"], fixed(number(r, "hausdorff_pct"), 3),
                         fixed(number(r, "mean_pct"), 4), fixed(number(r, "max_normal_angle_deg"), 1),
                         fixed(number(r, "p95_normal_angle_deg"), 1), fixed(number(r, "mean_normal_angle_deg"), 2),
                         fixed(number(r, "max_fold_deg"), 1), count(r, "folds"), count(r, "inverted_faces"),
                         validity(r), fixed(number(r, "seconds"), 3), fixed(number(r, "cpu_seconds"), 3), note])
        crossing = {"1": " The input intersects itself.", "0": " The input does not intersect itself."}
        out.append(f"Largest fold of the input: {fixed(number(first, 'input_max_fold_deg'), 1)} degrees."
                   f"{crossing.get(first.get('input_self_intersecting', '-1'), '')}\n")
        out.append(table(["level", "method", "vertices", "Hausdorff %", "mean %", "normals: max deg", "p95 deg",
                          "mean deg", "fold: max deg", "folds", "inverted faces", "validity", "seconds", "CPU s",
                          "notes"],
                         ["---:", ":---", "---:", "---:", "---:", "---:", "---:", "---:", "---:", "---:", "---:",
                          ":---", "---:", "---:", ":---"],
                         body) + "\n")
    return "\n".join(out)


def stage_table(rows):
    body = []
    for r in rows:
        if r["method"] == "ours" and r["study"] in ("levels", "deviation"):
            setting = ("L" if r["study"] == "levels" else "deviation ") + r["setting"]
            body.append([r["mesh"], setting, r["vertices"], r["iterations"], "yes" if r["converged"] == "1" else "no",
                         fixed(number(r, "seconds_classification"), 3), fixed(number(r, "seconds_cleanup"), 3),
                         fixed(number(r, "seconds_triangulation"), 3), fixed(number(r, "seconds_first_iteration"), 3),
                         fixed(number(r, "seconds"), 3), fixed(number(r, "hausdorff_pct"), 3)])
    return table(["mesh", "setting", "vertices", "iterations", "converged", "classification s", "cleanup s",
                  "wiring and triangulation s", "first iteration s", "whole call s", "Hausdorff %"],
                 [":---", ":---", "---:", "---:", ":---", "---:", "---:", "---:", "---:", "---:", "---:"], body)


EPSILON = [90.0, 60.0, 33.557, 17.341, 8.746, 4.383, 2.192, 1.096, 0.548]  # degrees, by level


def deviation_table(rows):
    body = []
    for r in rows:
        if r["method"] == "ours" and r["study"] == "deviation":
            degrees = float(r["setting"])
            level = next((l for l, e in enumerate(EPSILON) if e <= degrees), len(EPSILON) - 1)
            body.append([r["mesh"], r["setting"], level, r["vertices"], fixed(number(r, "hausdorff_pct"), 3),
                         fixed(number(r, "mean_pct"), 4), fixed(number(r, "max_normal_angle_deg"), 1),
                         fixed(number(r, "p95_normal_angle_deg"), 1), fixed(number(r, "mean_normal_angle_deg"), 2),
                         fixed(number(r, "seconds"), 3)])
    if not body:
        return "Not run in this mode."
    return table(["mesh", "max_normal_deviation deg", "level it chooses", "vertices", "Hausdorff %", "mean %",
                  "normals: max deg", "p95 deg", "mean deg", "seconds"],
                 [":---", "---:", "---:", "---:", "---:", "---:", "---:", "---:", "---:", "---:"], body)


def seed_runs(rows, mesh, level):
    """Ours at a level with every seed measured: seed 0 from the levels study, the others from the seeds study."""
    found = [r for r in ours(rows, mesh, "levels") if r["setting"] == str(level)]
    found += [r for r in ours(rows, mesh, "seeds") if r["setting"] == str(level)]
    return sorted(found, key=lambda r: int(number(r, "seed")))


def figure_8_table(rows, meshes):
    body = []
    seeds = sorted({int(number(r, "seed")) for m in meshes for l in FIGURE_8_LEVELS for r in seed_runs(rows, m, l)})
    for mesh in meshes:
        for level in reversed(FIGURE_8_LEVELS):
            runs = {int(number(r, "seed")): r for r in seed_runs(rows, mesh, level)}
            if not runs:
                continue
            counts = [number(r, "vertices") for r in runs.values()]
            paper = PAPER_FIGURE_8[mesh][level]
            body.append([mesh, level, paper] + [runs[s]["vertices"] if s in runs else "-" for s in seeds] +
                        [fixed(statistics.median(counts), 0), fixed(statistics.median(counts) / paper, 2),
                         fixed(statistics.median(number(r, "hausdorff_pct") for r in runs.values()), 3)])
    return ("**Figure 8** (vertex count against level, over the random seeds " +
            ", ".join(str(s) for s in seeds) + "):\n\n" + table(
                ["mesh", "level", "paper: vertices"] + [f"seed {s}" for s in seeds] +
                ["ours: median", "median / paper", "ours: median Hausdorff %"],
                [":---", "---:", "---:"] + ["---:"] * len(seeds) + ["---:", "---:", "---:"], body))


def paper_tables(rows, mode):
    out = []
    meshes = [m for m in ("triceratops", "fandisk") if m in mode.paper_meshes]
    if not meshes:
        return "Not run in this mode."
    out.append(figure_8_table(rows, meshes))
    body = []
    for mesh in meshes:
        for r in sorted(ours(rows, mesh, "levels"), key=lambda r: int(r["setting"])):
            body.append([mesh, r["setting"], gauss_triangles(int(r["setting"])), r["vertices"],
                         fixed(number(r, "hausdorff_pct"), 3), fixed(number(r, "mean_pct"), 4)])
    out.append("**Figure 9** (error against Gauss sphere samples):\n\n" + table(
        ["mesh", "level", "Gauss triangles", "vertices", "Hausdorff %", "mean %"],
        [":---", "---:", "---:", "---:", "---:", "---:"], body))
    body = []
    for mesh in meshes:
        for r in sorted(ours(rows, mesh, "iterations"), key=lambda r: (r["note"], int(r["setting"]))):
            body.append([mesh, r["note"].replace("level ", ""), r["setting"], r["iterations"], r["vertices"],
                         fixed(number(r, "hausdorff_pct"), 3), fixed(number(r, "mean_pct"), 4)])
    out.append("**Figure 10** (error and vertex count against iteration; a series stops once an iteration "
               "removes fewer than 0.1 % of the vertices):\n\n" + table(
                   ["mesh", "level", "iteration cap", "iterations run", "vertices", "Hausdorff %", "mean %"],
                   [":---", "---:", "---:", "---:", "---:", "---:", "---:"], body))
    return "\n\n".join(out)


def process_table(processes):
    body = []
    for p in processes:
        ok = p["exit_code"] == 0 and p["algorithm_seconds"]
        overhead = fixed(float(p["process_seconds"]) - float(p["algorithm_seconds"]), 3) if ok else "-"
        body.append([p["mesh"], p["input_faces"], p["method"], p["level"] or "-", p["exit_code"],
                     p["vertices"] or "-", fixed(float(p["algorithm_seconds"] or -1), 3),
                     fixed(float(p["algorithm_cpu_seconds"] or -1), 3), fixed(float(p["process_seconds"]), 3),
                     overhead, fixed(float(p["peak_mib"] or -1), 0), fixed(float(p.get("mesh_mib") or -1), 1)])
    return table(["mesh", "input faces", "method", "level", "exit", "vertices", "algorithm s", "algorithm CPU s",
                  "whole process s", "reading, conversions, writing s", "peak MiB", "mesh alone MiB"],
                 [":---", "---:", ":---", "---:", "---:", "---:", "---:", "---:", "---:", "---:", "---:", "---:"],
                 body)


# ------------------------------------------------- folds, validity, targets

FOLD_THRESHOLD_DEG = 150  # as fold_threshold_deg of approximation_quality


def count(row, key):
    x = number(row, key)
    return "-" if x < 0 else str(int(x))


def shape_measured(r):
    return number(r, "max_fold_deg") >= 0 and number(r, "manifold") >= 0


def validity_failures(r):
    """What fails of an output's validity: not a valid 2-manifold, topology, self-intersection, new vertices."""
    failed = []
    if r["manifold"] == "0":
        failed.append("not a 2-manifold")
    if r["topology_kept"] == "0":
        failed.append(f"topology changed ({r['components']} components, Euler {r['euler_characteristic']}, "
                      f"{r['boundary_cycles']} boundary cycles)")
    # An input that intersects itself leaves its outputs free to, where it
    # does (our guarantee is no self-intersection that the input did not
    # have; whether one is the input's is not measured): only the outputs of
    # inputs that do not intersect themselves fail this one.
    if r["self_intersecting"] == "1":
        failed.append("self-intersecting (the input too)" if input_self_intersects(r) else "self-intersecting")
    if number(r, "foreign_vertices") > 0:
        failed.append(f"{count(r, 'foreign_vertices')} vertices not the input's")
    return failed


def input_self_intersects(r):
    return r.get("input_self_intersecting", "-1") == "1"


def is_failure(failure):
    return failure != "self-intersecting (the input too)"


def validity(r):
    return "; ".join(validity_failures(r)) or "ok" if shape_measured(r) else "-"


def has_fold_or_inversion(r):
    return number(r, "folds") > 0 or number(r, "inverted_faces") > 0


def shape_section(rows):
    """Folds, inverted faces and validity of every method's outputs; the headline lines."""
    measured = [r for r in rows if shape_measured(r)]
    if not measured:
        return "Not measured (an older build of `approximation_quality`).", []
    body, headline = [], []
    groups = [(METHOD_NAMES[m], [r for r in measured if r["study"] == "levels" and r["method"] == m])
              for m in METHODS]
    groups.append(("ours, every study", [r for r in measured if r["method"] == "ours"]))
    for name, mine in groups:
        if not mine:
            continue
        folded = sum(1 for r in mine if number(r, "folds") > 0)
        inverted = sum(1 for r in mine if number(r, "inverted_faces") > 0)
        either = sum(1 for r in mine if has_fold_or_inversion(r))
        failing = [[x for x in validity_failures(r) if is_failure(x)] for r in mine]
        kind = lambda word: sum(1 for f in failing if any(word in x for x in f))
        invalid = sum(1 for f in failing if f)
        as_input = sum(1 for r in mine if r["self_intersecting"] == "1" and input_self_intersects(r))
        body.append([name, len(mine), folded, inverted, either,
                     fixed(max(number(r, "max_fold_deg") for r in mine), 1),
                     kind("not a 2-manifold"), kind("topology"), kind("self-intersecting"), as_input,
                     kind("not the input's"), invalid])
        headline.append(f"{name}: {either} of {len(mine)} outputs with a fold or an inverted face, {invalid} "
                        "failing validity")
    md = [table(["method", "outputs", "with a fold", "with an inverted face", "with either", "largest fold deg",
                 "not a 2-manifold", "topology changed", "self-intersecting", "self-intersecting, as the input",
                 "vertices not the input's", "any validity failure"],
                [":---"] + ["---:"] * 11, body)]
    # The largest fold per mesh and method, over the levels.
    body = []
    for mesh in dict.fromkeys(r["mesh"] for r in measured):
        mine = [r for r in measured if r["mesh"] == mesh and r["study"] == "levels"]
        if not mine:
            continue
        line = [mesh, fixed(number(mine[0], "input_max_fold_deg"), 1)]
        for method in METHODS:
            folds = [number(r, "max_fold_deg") for r in mine if r["method"] == method]
            line.append(fixed(max(folds), 1) if folds else "-")
        body.append(line)
    md.append("Largest fold per mesh, over the levels (degrees):\n\n" + table(
        ["mesh", "input"] + METHODS, [":---"] + ["---:"] * (len(METHODS) + 1), body))
    return "\n\n".join(md), headline


def ratio(a, b, digits=2):
    return fixed(a / b, digits) if a >= 0 and b > 0 else "-"


def level_row(rows, mesh, method, level, study="levels"):
    found = [r for r in rows if r["mesh"] == mesh and r["method"] == method and r["study"] == study
             and r["setting"] == str(level) and number(r, "vertices") > 0]
    return found[0] if found else None


def timing_runs(row):
    """How the times of a row were taken, for the text of a table."""
    runs = int(row.get("timing_runs", "1") or 1) if row else 1
    return f"medians of {runs} runs, the methods in turn" if runs > 1 else "one run of each"


def time_section(rows):
    """Our library call and first iteration against meshopt_simplify and GH, in the same run."""
    md, headline = [], []
    body = []
    for level in (2, 3):
        a = level_row(rows, BIG, "ours", level)
        if not a:
            continue
        m, g = level_row(rows, BIG, "meshopt", level), level_row(rows, BIG, "gh", level)
        ms = number(m, "seconds") if m else -1
        gs = number(g, "seconds") if g else -1
        whole, first = number(a, "seconds"), number(a, "seconds_first_iteration")
        cpu = ratio(number(a, "cpu_seconds"), number(m, "cpu_seconds") if m else -1)
        body.append([level, a["vertices"], fixed(whole, 3), fixed(first, 3), fixed(ms, 3), fixed(gs, 3),
                     ratio(whole, ms), cpu, ratio(first, ms), ratio(whole, gs), ratio(first, gs)])
        headline.append(f"{BIG} ({a['input_faces']} faces), level {level}: whole call / meshopt {ratio(whole, ms)} "
                        f"(CPU {cpu}), first iteration / meshopt {ratio(first, ms)}, whole call / GH {ratio(whole, gs)}")
    md.append(f"**{BIG}** (bunny00 Loop-subdivided twice; {timing_runs(level_row(rows, BIG, 'ours', 2))}; "
              "the visitor gives the first iteration's wall clock only):\n\n" + (table(
                  ["level", "vertices", "ours: whole call s", "ours: first iteration s", "meshopt s", "GH s",
                   "whole / meshopt", "CPU: whole / meshopt", "first iteration / meshopt", "whole / GH",
                   "first iteration / GH"], ["---:"] * 11, body) if body else "Not run in this mode."))
    cgal = pairs(rows, "levels", lambda r: r["mesh"] in ALL_MESHES and r["setting"] in ("1", "2", "3", "4"))
    body = []
    for peer in ("gh", "meshopt"):
        c = Comparison(cgal, peer)
        first = [number(p["ours"], "seconds_first_iteration") / number(p[peer], "seconds") for p in cgal.values()
                 if "ours" in p and peer in p and comparable(p["ours"], p[peer]) and number(p[peer], "seconds") > 0
                 and number(p["ours"], "seconds_first_iteration") >= 0]
        if c.seconds:
            body.append([METHOD_NAMES[peer], len(c.seconds), median(c.seconds), median(c.cpu), median(first)])
            headline.append(f"CGAL's meshes, levels 1-4 ({len(c.seconds)} pairs): median time ours / {peer} "
                            f"{median(c.seconds)} (CPU {median(c.cpu)}), first iteration / {peer} {median(first)}")
    meshes = sorted({m for m, _ in cgal})
    md.append(f"**CGAL's meshes** ({len(meshes)}: {', '.join(meshes)}), levels 1-4, the pairs at the same size:\n\n"
              + table(["peer", "pairs", "whole call / peer: median", "CPU: median", "first iteration / peer: median"],
                      [":---", "---:", "---:", "---:", "---:"], body))
    return "\n\n".join(md), headline


def scaling_section(rows, processes):
    """Time per input face at 0.3M, 1.2M and 4.8M faces, as ratios to 0.3M; peak memory over the mesh alone."""
    md, headline = [], []
    body = []
    for level in (2, 3):
        for key, what in (("seconds_first_iteration", "first iteration"), ("seconds", "whole call")):
            per_face = {}
            for mesh in SCALING:
                r = level_row(rows, mesh, "ours", level)
                if r and number(r, key) >= 0:
                    per_face[mesh] = 1e6 * number(r, key) / number(r, "input_faces")
            if not per_face:
                continue
            base = per_face.get(SCALING[0], -1)
            line = [level, what]
            for mesh in SCALING:
                line += [fixed(per_face.get(mesh, -1), 3), ratio(per_face.get(mesh, -1), base)]
            body.append(line)
            if base > 0 and len(per_face) > 1:
                headline.append(f"level {level}, {what} per input face, ratio to 0.3M faces: " + ", ".join(
                    f"{mesh} {ratio(per_face[mesh], base)}" for mesh in SCALING[1:] if mesh in per_face))
    header = ["level", "measure"]
    for mesh in SCALING:
        header += [f"{mesh}: us/face", "/ 0.3M"]
    md.append(table(header, ["---:", ":---"] + ["---:"] * (2 * len(SCALING)), body) if body
              else "Not run in this mode (it needs the bunny subdivided 1, 2 and 3 times).")
    body = []
    for mesh in SCALING:
        reader = [p for p in processes if p["mesh"] == mesh and p["method"] == "read" and p.get("mesh_mib")]
        peer = [p for p in processes if p["mesh"] == mesh and p["method"] == "meshopt" and p["exit_code"] == 0
                and p.get("call_peak_mib")]
        peer_call = float(peer[0]["call_peak_mib"]) if peer else -1
        for p in processes:
            if p["mesh"] == mesh and p["method"] == "ours" and p["exit_code"] == 0 and p["peak_mib"] and reader:
                alone = float(reader[0]["mesh_mib"])
                call = float(p.get("call_peak_mib") or -1)
                body.append([mesh, p["input_faces"], p["level"], fixed(float(p["peak_mib"]), 0), fixed(call, 0),
                             fixed(peer_call, 0), fixed(alone, 0), ratio(float(p["peak_mib"]), alone),
                             ratio(call, alone), ratio(peer_call, alone)])
                if mesh == SCALING[-1]:
                    headline.append(f"{mesh}, level {p['level']}: peak memory / the input mesh alone: our whole "
                                    f"process {ratio(float(p['peak_mib']), alone)}, our call alone "
                                    f"{ratio(call, alone)} (meshopt's call at level 2's count "
                                    f"{ratio(peer_call, alone)})")
    md.append("Peak memory (`VmHWM`) of our whole process (reading, approximation, writing), and of the call "
              "alone (the peak reset after the reading, with the mesh resident: the method's own memory), over "
              "the resident memory of the input `Surface_mesh` alone (a process that only reads it: `VmRSS` "
              "after the reading less before). meshoptimizer's call includes its conversion of the mesh to its "
              "arrays, at our level 2 count:\n\n" +
              (table(["mesh", "faces", "level", "ours: peak MiB", "ours: call peak MiB", "meshopt: call peak MiB",
                      "mesh alone MiB", "peak / mesh", "call / mesh", "meshopt call / mesh"],
                     [":---"] + ["---:"] * 9, body) if body else "Not run in this mode."))
    return "\n\n".join(md), headline


def parallel_section(rows):
    body, headline = [], []
    for r in rows:
        if r["study"] != "parallel" or r["method"] != "ours":
            continue
        seq = level_row(rows, r["mesh"], "ours", r["setting"])
        if not seq or number(r, "vertices") <= 0:
            body.append([r["mesh"], r["setting"], "-", "-", "-", "-", "-", "-", r["note"] or "no sequential run"])
            continue
        first = ratio(number(seq, "seconds_first_iteration"), number(r, "seconds_first_iteration"))
        whole = ratio(number(seq, "seconds"), number(r, "seconds"))
        body.append([r["mesh"], r["setting"], f"{seq['vertices']} / {r['vertices']}",
                     fixed(number(seq, "seconds_first_iteration"), 3), fixed(number(r, "seconds_first_iteration"), 3),
                     first, fixed(number(seq, "seconds"), 3), fixed(number(r, "seconds"), 3), whole])
        headline.append(f"{r['mesh']}, level {r['setting']}: Parallel_tag speed-up {first} (first iteration), "
                        f"{whole} (whole call)")
    if not body:
        return "Not run in this mode (or built without TBB).", headline
    return table(["mesh", "level", "vertices: sequential / parallel", "first iteration: Sequential_tag s",
                  "Parallel_tag s", "speed-up", "whole call: Sequential_tag s", "Parallel_tag s", "speed-up"],
                 [":---", "---:", "---:", "---:", "---:", "---:", "---:", "---:", "---:"], body), headline


def with_peers(rows, study):
    """Each run of ours in a study, with the meshopt and GH rows at its setting (None where missing)."""
    for r in rows:
        if r["study"] == study and r["method"] == "ours":
            yield (r, level_row(rows, r["mesh"], "meshopt", r["setting"], study),
                   level_row(rows, r["mesh"], "gh", r["setting"], study))


def cell(row, key, digits):
    return fixed(number(row, key), digits) if row else "-"


def error_driven_section(rows):
    """The error-driven mode against meshopt and GH at the same counts; paper mode with and without flip_edges."""
    studies = {"target", "max_error", "no_flip"}
    if not any(r["study"] in studies for r in rows):
        return ("Not measured: this build has no error-driven mode (configure with "
                "`-DGSS_BENCH_ERROR_DRIVEN=ON` once `approximate_triangle_mesh()` has `target_number_of_vertices`, "
                "`max_error` and `flip_edges`)."), []
    md, headline = [], []
    body = []
    levels = sorted({r["setting"] for r in rows if r["study"] == "target" and r["setting"].startswith("L")})
    level_names = f"{levels[0]}-{levels[-1]}" if levels else "-"
    classes = [(f"paper-mode counts ({level_names})", lambda r: r["setting"].startswith("L")),
               ("1, 3, 10 % of the input's vertices", lambda r: r["setting"].endswith("%")),
               ("all", lambda r: True)]
    for name, keep in classes:
        by_pair = pairs(rows, "target", lambda r: r["mesh"] in ALL_MESHES and keep(r))
        for peer in ("meshopt", "gh"):
            c = Comparison(by_pair, peer)
            if not c.hausdorff:
                continue
            body.append([name, METHOD_NAMES[peer], len(c.hausdorff), c.left_out, median(c.hausdorff), median(c.mean),
                         c.wins, c.ties, c.losses, median(c.seconds)])
            if name == "all":
                headline.append(f"error-driven, CGAL's meshes: median Hausdorff ours / {peer} {median(c.hausdorff)}, "
                                f"mean distance ours / {peer} {median(c.mean)}, ours lower / tie / {peer} lower "
                                f"{c.wins} / {c.ties} / {c.losses}")
    md.append(f"`target_number_of_vertices` at our paper-mode counts of levels {level_names.replace('L', '')} and at "
              "1, 3 and 10 % of the input's vertices, on CGAL's meshes; each peer driven to the vertex count ours reached:\n\n" + table(
                  ["targets", "peer", "pairs", "left out", "Hausdorff ours / peer: median",
                   "mean distance ours / peer: median", "ours lower", "tie", "peer lower", "seconds ours / peer"],
                  [":---", ":---", "---:", "---:", "---:", "---:", "---:", "---:", "---:", "---:"], body))
    body = []
    for r, m, g in with_peers(rows, "target"):
        body.append([r["mesh"], r["setting"], r["target_vertices"], r["vertices"],
                     {"1": "yes", "0": "no"}.get(r["target_reached"], "-")
                     + (" (skeleton released)" if r.get("skeleton_released") == "1" else ""),
                     cell(r, "hausdorff_pct", 3),
                     cell(m, "hausdorff_pct", 3), cell(g, "hausdorff_pct", 3), cell(r, "mean_pct", 4),
                     cell(m, "mean_pct", 4), count(r, "folds"), count(r, "inverted_faces"),
                     validity(r), cell(r, "seconds", 3), cell(m, "seconds", 3)])
    md.append(table(["mesh", "target", "target vertices", "ours: vertices", "reached", "ours: Hausdorff %",
                     "meshopt", "GH", "ours: mean %", "meshopt", "ours: folds", "inverted", "validity", "ours s",
                     "meshopt s"],
                    [":---", ":---", "---:", "---:", ":---", "---:", "---:", "---:", "---:", "---:", "---:", "---:",
                     ":---", "---:", "---:"], body))
    big = level_row(rows, BIG, "ours", "1%", "target")
    if big:
        m = level_row(rows, BIG, "meshopt", "1%", "target")
        ms = number(m, "seconds") if m else -1
        line = (f"{BIG} to 1 % of its vertices ({big['vertices']} vertices): time ours / meshopt "
                f"{ratio(number(big, 'seconds'), ms)} (whole call), "
                f"{ratio(number(big, 'seconds_first_iteration'), ms)} (first iteration), {timing_runs(big)}")
        md.append(line + ".")
        headline.append(line)
    body = []
    for r, m, g in with_peers(rows, "max_error"):
        h = number(r, "hausdorff_pct")
        within = "-" if h < 0 else "yes" if h <= float(r["setting"]) + HAUSDORFF_ACCURACY_PCT else "no"
        body.append([r["mesh"], r["setting"], r["vertices"], fixed(h, 3), within, cell(m, "hausdorff_pct", 3),
                     cell(g, "hausdorff_pct", 3), count(r, "folds"), validity(r)])
    if body:
        md.append("`max_error` (percent of the diagonal) and the symmetric Hausdorff distance reached (within: at "
                  f"most the bound, to {HAUSDORFF_ACCURACY_PCT} %); the peers at the vertex count of ours:\n\n" + table(
                      ["mesh", "max_error %", "ours: vertices", "ours: Hausdorff %", "within the bound", "meshopt",
                       "GH", "ours: folds", "validity"],
                      [":---", "---:", "---:", "---:", ":---", "---:", "---:", "---:", ":---"], body))
    body, with_flip, without = [], [], []
    for r in rows:
        if r["study"] != "no_flip" or r["method"] != "ours":
            continue
        f = level_row(rows, r["mesh"], "ours", r["setting"])
        if f:
            with_flip.append(f)
            without.append(r)
        body.append([r["mesh"], r["setting"], f["vertices"] if f else "-", r["vertices"],
                     fixed(number(f, "hausdorff_pct"), 3) if f else "-", fixed(number(r, "hausdorff_pct"), 3),
                     count(f, "folds") if f else "-", count(r, "folds"), count(f, "inverted_faces") if f else "-",
                     count(r, "inverted_faces"), validity(f) if f else "-", validity(r)])
    if body:
        h = [number(a, "hausdorff_pct") / number(b, "hausdorff_pct") for a, b in zip(with_flip, without)
             if number(a, "hausdorff_pct") >= 0 and number(b, "hausdorff_pct") > 0]
        total = lambda rs, key: sum(max(0, int(number(r, key))) for r in rs)
        line = (f"paper mode, flip_edges on / off: median Hausdorff ratio {median(h)}; outputs with a fold or an "
                f"inverted face {sum(map(has_fold_or_inversion, with_flip))} / {sum(map(has_fold_or_inversion, without))}"
                f"; folds {total(with_flip, 'folds')} / {total(without, 'folds')}")
        headline.append(line)
        md.append("Paper mode with `flip_edges` (the default: the levels study) and without (" + line + "):\n\n" + table(
            ["mesh", "level", "vertices: flip", "no flip", "Hausdorff %: flip", "no flip", "folds: flip", "no flip",
             "inverted: flip", "no flip", "validity: flip", "no flip"],
            [":---", "---:", "---:", "---:", "---:", "---:", "---:", "---:", "---:", "---:", ":---", ":---"], body))
    return "\n\n".join(md), headline


def figure_8_headline(rows, mode):
    lines = []
    for mesh in [m for m in ("fandisk", "triceratops") if m in mode.paper_meshes]:
        parts = []
        for level in FIGURE_8_LEVELS:
            counts = [number(r, "vertices") for r in seed_runs(rows, mesh, level)]
            if counts:
                paper = PAPER_FIGURE_8[mesh][level]
                parts.append(f"L{level} {statistics.median(counts):.0f} vs {paper} "
                             f"({statistics.median(counts) / paper:.2f})")
        if parts:
            lines.append(f"Figure 8, {mesh}, median over {len(seed_runs(rows, mesh, 1))} seeds: " + ", ".join(parts))
    return lines


def timing_text(mode):
    """Which inputs' methods were timed more than once, for the notes on times."""
    timed = ([f"the subdivided bunnies ({TIMING_RUNS} runs)"] if mode.scaled else []) + \
        ([f"{', '.join(mode.meshes)} ({mode.timing_runs} runs)"] if mode.timing_runs > 1 else [])
    if not timed:
        return ""
    return (f"On {' and '.join(timed)}, each method of the levels and error-driven studies ran that many times, "
            "in turn with the others, and is given at its run of median time (the runs give the same mesh). ")


def write_report(out, mode_name, mode, rows, processes, plots, pictures, reports, header, problems):
    rel = lambda p: os.path.relpath(p, out)
    md = ["# Benchmark report: Gaussian sphere sampling surface approximation", "",
          f"Produced by `python3 benchmark/run_benchmarks.py --mode {mode_name}`; raw figures in `results/`.", ""]
    md += header + [""]
    if problems:
        md += ["**This run is incomplete**; what is missing:", ""] + [f"- {p}" for p in problems] + [""]
    md += ["## How it is measured", "",
           "- **Inputs**: CGAL's data meshes (`data/meshes` of Debian's `libcgal-demo`); `bunny00_xS` is "
           "`bunny00.off` Loop-subdivided S times by CGAL's `Subdivision_method_3`.",
           "- **Ours**: `approximate_triangle_mesh()` with `Sequential_tag`, `random_seed(0)`, at levels "
           f"{', '.join(str(l) for l in mode.levels)} (more levels and `max_normal_deviation` below), "
           "at most 100 iterations, stopping at the first that removes fewer than 0.1 % of the vertices (the "
           "default `min_removed_fraction`). Its time is that of the whole "
           "call, which includes the copy of the input into its working mesh and the validity checks.",
           "- **Peers, driven to our vertex count at each level**: CGAL VSA (`HIERARCHICAL` seeding, 30 "
           f"iterations; `max_number_of_proxies` searched, at most {mode.vsa_tries} runs, until its anchors are "
           "within 3 % of our count); CGAL `edge_collapse` with `GarlandHeckbert_plane_policies` and with the "
           "Lindstrom-Turk cost and placement, stopped at our count; `meshopt_simplify` (`target_error` 1, no "
           "option; target index count searched until within 1 %); OpenMesh's `DecimaterT` with `ModQuadricT` "
           "(no error bound) and `ModNormalFlippingT` (its default, no normal turned by more than 90 degrees) "
           "`decimate_to` our count. All in double precision except meshoptimizer (float) and the quadrics of our "
           "error-driven mode (float, each in a frame at its vertex).",
           "- **Errors**: symmetric Hausdorff distance by `PMP::bounded_error_symmetric_Hausdorff_distance` "
           "(error bound 1e-4 of the diagonal); mean distance over 100000 points sampled uniformly on each mesh, "
           "both directions averaged; both in percent of the input's bounding-box diagonal. Normal deviation: "
           "for each input face, the angle between its normal and that of the output face nearest to its "
           "centroid (the face that replaces it), the largest, the 95th percentile by area and the mean by area. "
           "Near a sharp crease the nearest output face may lie across it, so the largest angle is often that "
           "of the crease (90 degrees on fandisk) for every method; the percentile and the mean tell them apart. "
           "An output that the harness had to reorient and that came out inside out is measured reversed "
           "(noted).",
           "- **Times**: algorithm seconds are the wall clock of the call alone (no I/O, no conversion into the "
           "peer's data structure, no garbage collection; for VSA the run kept by the search; for meshoptimizer "
           "the run kept), with its processor time beside it, less disturbed by the other processes. "
           + timing_text(mode) + "Whole-process runs start one program per method that reads the OFF file, runs, writes the output "
           "OFF file and reports its peak resident memory (`VmHWM`).",
           ""]
    shape_md, shape_lines = shape_section(rows)
    time_md, time_lines = time_section(rows)
    scaling_md, scaling_lines = scaling_section(rows, processes)
    parallel_md, parallel_lines = parallel_section(rows)
    error_md, error_lines = error_driven_section(rows)
    headline = shape_lines + time_lines + scaling_lines + parallel_lines + error_lines + figure_8_headline(rows, mode)
    md += ["## Targets", "", "The ratios of this run that the project's targets are stated in (the sections below "
           "give their parts):", ""] + [f"- {line}" for line in headline] + [""]
    md += ["## Summary", "", summary_table(rows), "",
           "Over the mesh/level pairs where the peer's output was measured and has our vertex count within 3 % "
           "(the others are left out: VSA at its largest proxy count, an edge collapse that ran out of "
           "collapsible edges; the notes of the tables below say which). Ratios below 1 favour ours; a tie is "
           f"a Hausdorff difference within {HAUSDORFF_ACCURACY_PCT} % of the diagonal, the accuracy asked of "
           "CGAL's bounded Hausdorff distance.", ""]
    if plots:
        md += ["## Plots", ""] + [f"![{os.path.basename(p)}]({rel(p)})" for p in plots] + [""]
    md += ["## Folds, inverted faces and validity", "",
           "Of every method's outputs at our levels (and, last row, of every run of ours). A **fold**: two adjacent "
           "output faces whose normals make more than "
           f"{FOLD_THRESHOLD_DEG} degrees and more than the input's own largest fold (given per mesh), a fold that "
           "the input does not have. An **inverted face**: an output face whose normal points against that of the "
           "input face nearest to its centroid (dot product below 0). **Validity**: a valid 2-manifold as the "
           "method returned it (no orientation or repair by the harness, no non-manifold vertex); each connected "
           "component's Euler characteristic and number of boundary cycles the same as the input's (the sorted "
           "lists compared; a lone vertex is a component); no self-intersection (`PMP::does_self_intersect`, "
           "which counts a degenerate face as one), where the input has none: of an input that intersects itself "
           "(said per mesh below), a self-intersecting output is counted apart (*as the input*) and not as a "
           "failure, whether its intersections are the input's not being measured; every output vertex an input vertex with bit-identical "
           "coordinates (the edge collapses place new vertices, so they fail this one by design; meshoptimizer's "
           "indices are mapped back to the input's double coordinates).", "", shape_md, ""]
    md += ["## Our time against meshoptimizer and Garland-Heckbert", "",
           "Ours: the `approximate_triangle_mesh()` call alone (no reading, writing or measuring) and its first "
           "iteration (the visitor's seconds); the peers as above, to the same vertex count, in the same run.", "",
           time_md, ""]
    md += ["## Scaling", "", "Ours, sequential, on bunny00 Loop-subdivided 1, 2 and 3 times: microseconds per input "
           "face and their ratio to the 0.3M-face value.", "", scaling_md, ""]
    md += ["## Parallel", "", "Ours with `CGAL::Parallel_tag` against `Sequential_tag`, in the same run "
           f"({os.cpu_count()} hardware threads, shared).", "", parallel_md, ""]
    md += ["## Error-driven mode", "", error_md, ""]
    md += ["## Error, normal deviation and time at equal vertex count", "", quality_tables(rows), ""]
    md += ["## Ours: iterations and stages", "", stage_table(rows), ""]
    md += ["## Ours by `max_normal_deviation`", "", deviation_table(rows), ""]
    md += ["## The paper's figures reproduced", "", paper_tables(rows, mode), ""]
    md += ["## Whole-process runs", "", "Ours at every level, the peers at our level 2 vertex count.", "",
           process_table(processes), ""]
    if pictures:
        md += ["## Pictures", "", "Left to right: the input, ours, Garland-Heckbert and VSA at our level 2 "
               "vertex count.", ""] + [f"![{os.path.basename(p)}]({rel(p)})" for p in pictures] + [""]
    for program, path in reports:
        with open(path) as f:
            body = f.read().splitlines()
        md += [f"## {program}", "", f"Its own report, `results/{os.path.basename(path)}`, follows.", ""]
        md += ["#" + line if line.startswith("#") else line for line in body[1:]] + [""]
    path = os.path.join(out, "RESULTS.md")
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(md))
    os.replace(path + ".tmp", path)
    return path


# -------------------------------------------------------------------- check

def expected_runs(mode, can):
    """(mesh, study, setting, methods, seed) that the mode measures with what the build can."""
    peers = METHODS if mode.methods is None else ["ours"] + mode.methods
    runs = [(mesh, "levels", str(level), peers, 0) for mesh in mode.meshes for level in mode.levels]
    runs += [(mesh, "seeds", str(level), ["ours"], seed) for mesh in mode.paper_meshes for seed in mode.seeds
             for level in FIGURE_8_LEVELS]
    for sc in mode.scaled:
        name = f"{sc.mesh}_x{sc.steps}"
        peers = [m for m in sc.methods.split(",") if m]
        runs += [(name, "levels", level, ["ours"] + peers, 0) for level in sc.levels.split(",")]
        runs += [(name, "levels", level, ["ours"], 0) for level in sc.ours_levels.split(",") if level]
        if can["tbb"]:
            runs += [(name, "parallel", level, ["ours"], 0) for level in sc.parallel_levels.split(",") if level]
        if can["error_driven"]:
            runs += [(name, "target", t, ["ours"] + sc.target_methods.split(","), 0)
                     for t in sc.targets.split(",") if t]
    if can["error_driven"]:
        e = mode.error_driven
        for mesh in mode.meshes:
            runs += [(mesh, "target", t, ["ours"] + e.methods.split(","), 0) for t in e.targets]
            runs += [(mesh, "max_error", d, ["ours"] + e.methods.split(","), 0) for d in e.max_errors]
            runs += [(mesh, "no_flip", str(level), ["ours"], 0) for level in e.no_flip_levels]
    return runs


# The columns of the folds and the validity, measured for every output.
SHAPE_COLUMNS = ["input_max_fold_deg", "max_fold_deg", "folds", "inverted_faces", "manifold", "components",
                 "topology_kept", "self_intersecting", "foreign_vertices"]


def check(rows, processes, plots, pictures, mode, can):
    """What the harness promises, whatever the timings: a failed check is an error of the harness."""
    problems = []
    if mode.error_driven and mode is MODES["full"] and not can["error_driven"]:
        problems.append("the error-driven mode was not measured: configure with -DGSS_BENCH_ERROR_DRIVEN=ON")
    for mesh, study, setting, methods, seed in expected_runs(mode, can):
        for method in methods:
            what = f"{mesh} {study} {setting}{f' seed {seed}' if seed else ''} {method}"
            r = [x for x in rows if x["mesh"] == mesh and x["study"] == study and x["setting"] == setting
                 and x["method"] == method and (method != "ours" or int(number(x, "seed")) == seed)]
            if not r or number(r[0], "vertices") <= 0 or number(r[0], "hausdorff_pct") < 0 \
                    or number(r[0], "max_normal_angle_deg") < 0:
                problems.append(f"{what}: no measured output")
                continue
            missing = [c for c in SHAPE_COLUMNS if number(r[0], c) < 0]
            if study in ("levels", "target", "max_error") and method != "vsa" and mesh in mode.meshes \
                    and int(r[0].get("timing_runs") or 1) != mode.timing_runs:
                problems.append(f"{what}: timed {r[0].get('timing_runs') or 1} times, not {mode.timing_runs}")
            if method == "ours" and number(r[0], "seconds_first_iteration") < 0:
                missing.append("seconds_first_iteration")
            if missing:
                problems.append(f"{what}: no {', '.join(missing)}")
    for mesh in mode.paper_meshes:
        for level in range(0, 7):
            if not [x for x in ours(rows, mesh, "levels") if x["setting"] == str(level)]:
                problems.append(f"{mesh} level {level}: no row for Figure 9")
        for level in ("2", "3"):
            if not [x for x in ours(rows, mesh, "iterations") if x["note"] == f"level {level}"]:
                problems.append(f"{mesh} level {level}: no row for Figure 10")
    for mesh in mode.process_meshes:
        runs = [x for x in processes if x["mesh"] == mesh]
        if not runs:
            problems.append(f"{mesh}: no whole-process run")
        for p in runs:
            if p["exit_code"] != 0 or not p["peak_mib"]:
                problems.append(f"{mesh} {p['method']} level {p['level']}: whole-process run ended with "
                                f"{describe_exit(p['exit_code'])}")
        if not [p for p in runs if p["method"] == "read" and p.get("mesh_mib")]:
            problems.append(f"{mesh}: no memory of the mesh alone (the `read` process)")
    for p in plots:
        if not os.path.isfile(p) or os.path.getsize(p) == 0:
            problems.append(f"{os.path.basename(p)} was not written")
    if mode.pictures and not pictures:
        problems.append("no pictures: they need f3d, xvfb-run and convert (Debian f3d xvfb xauth imagemagick)")
    return problems


def report_only(out):
    """The plots and the report again, from the raw figures and the header of an earlier run in out."""
    results = os.path.join(out, "results")
    try:
        with open(os.path.join(out, "RESULTS.md")) as f:
            header = [line.rstrip("\n") for line in f if line.startswith(("- Mode:", "- Commit:", "- Machine:",
                                                                           "- Load average", "- Packages:"))][:5]
        mode_name = header[0].split("`")[1]
        mode = MODES[mode_name]
    except (OSError, IndexError, KeyError):
        fail(f"no report of an earlier run in {out} (its RESULTS.md gives the mode and the machine)", 2)
    rows = []
    for name in sorted(os.listdir(results)):
        if name.startswith("quality_") and name.endswith(".csv"):
            rows += read_csv(os.path.join(results, name))
    processes = read_csv(os.path.join(results, "processes.csv")) \
        if os.path.isfile(os.path.join(results, "processes.csv")) else []
    for p in processes:
        p["exit_code"] = int(p["exit_code"])
        p.setdefault("mesh_mib", "")
    reports = [(program, os.path.join(results, program + ".md"))
               for program in ("classification_throughput", "approximation_scaling")
               if os.path.isfile(os.path.join(results, program + ".md"))]
    pictures_dir = os.path.join(out, "pictures")
    pictures = sorted(os.path.join(pictures_dir, p) for p in os.listdir(pictures_dir)) \
        if os.path.isdir(pictures_dir) else []
    with tempfile.TemporaryDirectory(prefix="gss_benchmark_") as work:
        plots = make_plots(rows, processes, mode, os.path.join(out, "plots"), work)
    report = os.path.join(out, "RESULTS.md")
    # What the build could measure, as far as the rows tell.
    can = {"error_driven": any(r["study"] in ("target", "max_error", "no_flip") for r in rows),
           "tbb": any(r["study"] == "parallel" and number(r, "vertices") > 0 for r in rows)}
    problems = check(rows, processes, plots, pictures, mode, can)
    write_report(out, mode_name, mode, rows, processes, plots, pictures, reports, header, problems)
    return finish(report, problems)


def finish(report, problems):
    if not os.path.isfile(report) or os.path.getsize(report) == 0:
        problems = problems + [f"{os.path.basename(report)} was not written"]
    for p in problems:
        print("check failed: " + p, file=sys.stderr)
    print(f"wrote {report}", file=sys.stderr)
    return 1 if problems else 0


def make_plots(rows, processes, mode, plots_dir, work):
    plots = [os.path.join(plots_dir, "error_against_vertices.png"),
             os.path.join(plots_dir, "mean_error_against_vertices.png"),
             os.path.join(plots_dir, "time_against_size.png")]
    plot_error_against_vertices(rows, "hausdorff_pct", "Hausdorff, % of diagonal", plots[0], work)
    plot_error_against_vertices(rows, "mean_pct", "mean distance, % of diagonal", plots[1], work)
    plot_time_against_size(rows, processes, plots[2], work)
    return plots + plot_paper_figures(rows, mode, plots_dir, work)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--mode", choices=sorted(MODES), default="quick")
    parser.add_argument("--bin", default=os.path.join(ROOT, "build", "bin"), help="folder of the built programs")
    parser.add_argument("--data", default=os.path.join(ROOT, "data", "meshes"), help="CGAL's data/meshes folder")
    parser.add_argument("--out", help="output folder (default: benchmark/ in full mode, else build/benchmark_MODE)")
    parser.add_argument("--report-only", action="store_true",
                        help="rebuild the plots and RESULTS.md from the CSV files of an earlier run in --out "
                             "(its mode is read from its RESULTS.md)")
    args = parser.parse_args()
    mode = MODES[args.mode]
    out = args.out or (HERE if args.mode == "full" else os.path.join(ROOT, "build", "benchmark_" + args.mode))
    if not shutil.which("gnuplot"):
        fail("gnuplot not found (Debian package gnuplot-nox)", 2)
    if args.report_only:
        return report_only(out)
    needed = ["approximation_quality"] + (["classification_throughput", "approximation_scaling"] if mode.programs else [])
    for program in needed:
        if not os.access(os.path.join(args.bin, program), os.X_OK):
            fail(f"{program} not found in {args.bin}: build the project first (scripts/setup.sh)", 2)
    os.makedirs(os.path.join(out, "results"), exist_ok=True)
    plots_dir = os.path.join(out, "plots")
    os.makedirs(plots_dir, exist_ok=True)

    started = datetime.datetime.now(datetime.timezone.utc)
    commit = measured_commit()
    with open("/proc/loadavg") as f:
        load_before = " / ".join(f.read().split()[:3])
    clock = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="gss_benchmark_") as work:
        can = capabilities(args)
        rows, paths, failures = measure_meshes(args, mode, can, out, work)
        write_csv(os.path.join(out, "results", "quality.csv"), rows)
        processes = process_runs(args, mode, rows, paths, work)
        write_csv(os.path.join(out, "results", "processes.csv"), processes)
        reports = other_programs(args, out, failures) if mode.programs else []
        plots = make_plots(rows, processes, mode, plots_dir, work)
        pictures = render_pictures(rows, paths, out, work) if mode.pictures else []
        minutes = (time.perf_counter() - clock) / 60
        report = os.path.join(out, "RESULTS.md")
        problems = failures + check(rows, processes, plots, pictures, mode, can)
        write_report(out, args.mode, mode, rows, processes, plots, pictures, reports,
                     machine_lines(args.mode, started, minutes, load_before, commit), problems)
    return finish(report, problems)


if __name__ == "__main__":
    sys.exit(main())
