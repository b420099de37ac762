"""Turns the benchmarks' results into the project's Markdown table: Google
Benchmark's JSON of every repetition (PhysCamBenchmarks), the volume tools'
JSON (Testing/Benchmarks/bench_volume_field.py) and the peak memory's JSON
(Testing/Benchmarks/bench_memory.py). Each row gives the median and the
minimum of its repetitions, PhysCam's beside its anchor's, and the ratio of
the medians; a row that could not be measured says why.

  benchmark_table.py BENCHMARKS.json VOLUMES.json MEMORY.json WHY.txt [WEB.json]
  benchmark_table.py --web-section WEB.json     (that section alone)
(WHY.txt: lines "what: why" for the tools the script could not install;
WEB.json: Testing/Benchmarks/bench_web.py's)
"""
import json
import platform
import statistics
import sys


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


def web_section(web):
    """The web view's section: key to frame and bytes a frame, binary beside base64."""
    results = web.get("web", {})
    lines = ["## The web view\n",
             "`Testing/Benchmarks/bench_web.py`: the built-in building at %dx%d in Debian's headless "
             "Chromium, the two servers at once and the presses alternating between them. Key to "
             "frame: from the keydown's time in the page to the load of the first frame after it. "
             "Bytes: what the page's websocket received while the camera moved, over the frames "
             "shown.\n" % tuple(web.get("size", (960, 600))),
             "| frames | presses | key to frame, median | 95th percentile | bytes a frame |",
             "|---|---|---|---|---|"]
    names = {"binary": "binary messages (physcam.web)", "base64": "base64 in the state (the prototype's path)"}
    for mode in ("binary", "base64"):
        r = results.get(mode)
        if r is None:
            lines.append("| %s | not measured: %s | | | |" % (names[mode], web.get("error", "no result")))
        else:
            lines.append("| %s | %d | %.1f ms | %.1f ms | %.0f |" % (
                names[mode], r["presses"], r["median_ms"], r["p95_ms"], r["bytes_per_frame"]))
    b, a = results.get("binary"), results.get("base64")
    if a and b:
        lines.append("\nRatios (base64 / binary): key to frame %.2f (median), %.2f (95th percentile); "
                     "bytes a frame %.2f." % (a["median_ms"] / b["median_ms"], a["p95_ms"] / b["p95_ms"],
                                             a["bytes_per_frame"] / b["bytes_per_frame"]))
    return "\n".join(lines)


if len(sys.argv) > 2 and sys.argv[1] == "--web-section":
    print(web_section(load(sys.argv[2])))
    sys.exit(0)

data = load(sys.argv[1])
web = load(sys.argv[5]) if len(sys.argv) > 5 else {}
volumes = load(sys.argv[2]) if len(sys.argv) > 2 else {}
memory = load(sys.argv[3]) if len(sys.argv) > 3 else {}
why = {}
if len(sys.argv) > 4:
    try:
        with open(sys.argv[4]) as f:
            for line in f:
                if ":" in line:
                    k, v = line.split(":", 1)
                    why[k.strip()] = v.strip()
    except OSError:
        pass

# Every repetition's time of each benchmark, in ns; and its counters.
times = {}
counters = {}
errors = {}
for b in data.get("benchmarks", []):
    if b.get("run_type") != "iteration":
        continue
    name = b["run_name"]
    if b.get("error_occurred"):
        errors[name] = b.get("error_message", "skipped")
        continue
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b.get("time_unit", "ns")]
    times.setdefault(name, []).append(b["real_time"] * scale)
    counters[name] = b


def stats(name):
    t = times.get(name)
    return (statistics.median(t), min(t)) if t else None


def show(t):
    if t >= 1e9:
        return "%.3g s" % (t / 1e9)
    if t >= 1e6:
        return "%.3g ms" % (t / 1e6)
    if t >= 1e3:
        return "%.3g µs" % (t / 1e3)
    return "%.3g ns" % t


def both(s):
    return "%s (min %s)" % (show(s[0]), show(s[1]))


def ratio(a, b):
    r = b / a
    return ("%.2f" % r) if r < 10 else ("%.0f" % r)


rows = []


def absent(name, tool=None):
    if name in errors:
        return "not measured: " + errors[name]
    if tool and tool in why:
        return "not measured: " + why[tool]
    return "not measured: not in this build of PhysCamBenchmarks"


def row(label, name, baseline=None, baseline_label="", baseline_stats=None, tool=None):
    s = stats(name)
    if s is None:
        rows.append("| %s | %s | | |" % (label, absent(name)))
        return
    if baseline_stats is None and baseline is not None:
        baseline_stats = stats(baseline)
        if baseline_stats is None:
            rows.append("| %s | %s | %s %s | |" % (label, both(s), baseline_label, absent(baseline, tool)))
            return
    if baseline_stats:
        rows.append("| %s | %s | %s %s | %s× |" % (label, both(s), baseline_label,
                                                   both(baseline_stats), ratio(s[0], baseline_stats[0])))
    else:
        rows.append("| %s | %s | | |" % (label, both(s)))


row("one model step, velocity preset (turning)", "ModelStep/velocity")
row("one model step, walk (keep-horizon, keep-height, static friction)", "ModelStep/walk_keep_horizon_height")
row("one model step, inspect (static springs)", "ModelStep/inspect_static_springs")
row("one model step, asymmetric inertia (gyroscopic solve)", "ModelStep/explore_asymmetric_inertia")
row("a style tick without the render", "PhysicalStyleTick", "FlightStyleTick", "`vtkInteractorStyleFlight` tick")
for target, label in (("1", "carrying a light"), ("2", "carrying a prop"), ("3", "orbiting a pivot")):
    row("a controller step, %s" % label, "ControllerStep/target:" + target,
        "ControllerStep/target:0", "the camera's step")
for n in ("128", "512"):
    row("one sample of a %s³ field" % n, "FieldSample/" + n, "ProbeFilterOnePoint/" + n, "one-point `vtkProbeFilter`")
for n, label in (("10000", "10⁴"), ("100000", "10⁵"), ("1000000", "10⁶")):
    name = "ImplicitDistance16Scaled/%s/real_time" % n
    scaled = [c * 1e9 for c in [b["seconds_for_128_cubed"] for b in
              data.get("benchmarks", []) if b.get("run_type") == "iteration" and b["run_name"] == name]]
    base = (statistics.median(scaled), min(scaled)) if scaled else None
    row("128³ proximity field, %s triangles" % label, "ProximityField128/%s/real_time" % n,
        baseline_label="`vtkImplicitPolyDataDistance` per point ×128³", baseline_stats=base)
row("one model step of the walker, no field", "ModelStepAgainstAWall/body:0")
row("one model step of the walker sliding along a wall (body, legs, contact)",
    "ModelStepAgainstAWall/body:1", "ModelStepAgainstAWall/body:0", "the same step without a field")
for n in ("128", "512"):
    row("one sample and gradient of a %s³ field" % n, "FieldSampleWithGradient/" + n,
        "FieldSample/" + n, "the sample alone")
for w in ("1", "3", "20", "57"):
    row("128³ proximity field, 10⁶ triangles, the whole grid (exact band of 3 cells)",
        "ProximityField128/1000000/real_time", "OpenVdbMeshToLevelSet/%s/real_time" % w,
        "OpenVDB's mesh-to-level-set, a band of %s voxel%s," % (w, "" if w == "1" else "s"),
        tool="OpenVDB")
for which, label in (("0", "Colin27 (181 × 217 × 181), signed"), ("512", "512³ hollow sphere, signed")):
    row("%s: `vtkVolumeProximityField`" % label, "VolumeField/%s/iterations:1/real_time" % which,
        "ItkSignedMaurer/%s/iterations:1/real_time" % which, "ITK's signed Maurer distance map",
        tool="ITK")
volume_frame = "VentricleFrame/mode:1/slices:0/iterations:24/real_time"
for name, label in (("mode:0/slices:0", "the walls, lit from the eye (the endoscopic view)"),
                    ("mode:0/slices:1", "the walls, and the three slices beside them"),
                    ("mode:2/slices:0", "the walls in the volume rendering (both)")):
    row("a frame inside Colin27's ventricle at 960 × 600: %s" % label,
        "VentricleFrame/%s/iterations:24/real_time" % name, volume_frame,
        "its volume rendering", tool="rendering")
row("decode a HID report and run the pipeline", "HidReportAndPipeline")
row("decode a Spaceball packet and run the pipeline", "SpaceballPacketAndPipeline")
row("decode a Magellan packet and run the pipeline", "MagellanPacketAndPipeline")

# The volume tools of Python, side by side in one run of their own.
volume_rows = []
for volume, tools in volumes.items():
    ours = tools.get("vtkVolumeProximityField", tools.get("vtkProximityField", {}))
    for tool, r in tools.items():
        label = "%s: %s" % (volume.split("/")[-1], tool)
        if "error" in r:
            volume_rows.append("| %s | not measured: %s | | |" % (label, r["error"]))
            continue
        s = (r["median"] * 1e9, r["min"] * 1e9)
        peak = "%.1f" % (r["peak_bytes"] / max(1, r["points"]))
        if tool in ("vtkVolumeProximityField", "vtkProximityField") or "median" not in ours:
            volume_rows.append("| %s | %s | %s | |" % (label, both(s), peak))
        else:
            volume_rows.append("| %s | %s | %s | %s× |" % (label, both(s), peak,
                                                          ratio(ours["median"] * 1e9, s[0])))
for tool, reason in why.items():
    if tool in ("edt", "SciPy", "fcpw", "Open3D", "libigl"):
        volume_rows.append("| %s | not measured: %s | | |" % (tool, reason))

memory_rows = []
for name, r in memory.items():
    if "error" in r:
        memory_rows.append("| `%s` | not measured: %s |" % (name, r["error"]))
    else:
        memory_rows.append("| `%s` | %.1f |" % (name, r["peak_bytes"] / max(1, r["points"])))

context = data.get("context", {})
repetitions = data["benchmarks"][0].get("repetitions", "?") if data.get("benchmarks") else "?"
print("# Benchmarks\n")
print("Measured by `scripts/benchmark` in one run: the median and the minimum of %s repetitions "
      "(Google Benchmark), the tools PhysCam is compared with installed by the script." % repetitions)
print("Machine: %s, %s CPUs at %s MHz, %s. PhysCam built Release; Debian's Google Benchmark "
      "library reports itself as a %s build (its own code, not the code measured).\n" % (
          platform.processor() or platform.machine(), context.get("num_cpus", "?"),
          context.get("mhz_per_cpu", "?"), platform.platform(), context.get("library_build_type", "?")))
print("| benchmark | PhysCam | anchor | ratio of the medians (anchor / PhysCam) |")
print("|---|---|---|---|")
print("\n".join(rows))
if volume_rows:
    print("\n## The fields beside the Python tools\n")
    print("`Testing/Benchmarks/bench_volume_field.py` and `bench_mesh_field.py`, each run in a "
          "process of its own: the time, and the peak resident memory in bytes a grid point (the "
          "input and the interpreter included).\n")
    print("| field: tool | time | peak bytes a point | ratio of the medians (tool / PhysCam) |")
    print("|---|---|---|---|")
    print("\n".join(volume_rows))
if memory_rows:
    print("\n## Peak memory\n")
    print("Each benchmark of `PhysCamBenchmarks` alone in a process of its own "
          "(`Testing/Benchmarks/bench_memory.py`): the peak resident memory in bytes a grid point, "
          "the input volume, made the same way for both, included.\n")
    print("| benchmark | peak bytes a point |")
    print("|---|---|")
    print("\n".join(memory_rows))
if web:
    print("\n" + web_section(web))
