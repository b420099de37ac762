"""Turns Google Benchmark's JSON into the project's Markdown table, with the
ratios of each PhysCam benchmark to the VTK baseline run beside it."""
import json
import platform
import sys

with open(sys.argv[1]) as f:
    data = json.load(f)

mean = {}
for b in data["benchmarks"]:
    if b.get("aggregate_name") == "mean":
        mean[b["run_name"]] = b

def ns(name):
    b = mean[name]
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b.get("time_unit", "ns")]
    return b["real_time"] * scale

def show(t):
    if t >= 1e9:
        return "%.3g s" % (t / 1e9)
    if t >= 1e6:
        return "%.3g ms" % (t / 1e6)
    if t >= 1e3:
        return "%.3g µs" % (t / 1e3)
    return "%.3g ns" % t

rows = []
def row(label, name, baseline=None, baseline_label="", baseline_ns=None):
    if name not in mean:
        return
    t = ns(name)
    if baseline_ns is None and baseline in mean:
        baseline_ns = ns(baseline)
    if baseline_ns:
        ratio = baseline_ns / t
        rows.append("| %s | %s | %s %s | %s× |" % (label, show(t), baseline_label, show(baseline_ns),
                                                   ("%.2f" % ratio) if ratio < 10 else ("%.0f" % ratio)))
    else:
        rows.append("| %s | %s | | |" % (label, show(t)))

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
    base = mean[name]["seconds_for_128_cubed"] * 1e9 if name in mean else None
    row("128³ proximity field, %s triangles" % label, "ProximityField128/%s/real_time" % n,
        baseline_label="`vtkImplicitPolyDataDistance` per point ×128³", baseline_ns=base)
row("one model step of the walker, no field", "ModelStepAgainstAWall/body:0")
row("one model step of the walker sliding along a wall (body, legs, contact)",
    "ModelStepAgainstAWall/body:1")
for n in ("128", "512"):
    row("one sample and gradient of a %s³ field" % n, "FieldSampleWithGradient/" + n,
        "FieldSample/" + n, "the sample alone")
for w in ("1", "3", "20"):
    name = "OpenVdbMeshToLevelSet/%s/real_time" % w
    if name in mean:
        row("128³ proximity field, 10⁶ triangles, the whole grid", "ProximityField128/1000000/real_time",
            name, "OpenVDB's mesh-to-level-set, a band of %s voxel%s," % (w, "" if w == "1" else "s"))
row("decode a HID report and run the pipeline", "HidReportAndPipeline")
row("decode a Spaceball packet and run the pipeline", "SpaceballPacketAndPipeline")
row("decode a Magellan packet and run the pipeline", "MagellanPacketAndPipeline")

context = data.get("context", {})
print("# Benchmarks\n")
print("Measured by `scripts/benchmark` in one run: the mean of %s repetitions (Google Benchmark)." %
      (data["benchmarks"][0].get("repetitions", "?") if data["benchmarks"] else "?"))
print("Machine: %s, %s CPUs at %s MHz, %s. PhysCam built Release; Debian's Google Benchmark "
      "library reports itself as a %s build (its own code, not the code measured).\n" % (
    platform.processor() or platform.machine(), context.get("num_cpus", "?"),
    context.get("mhz_per_cpu", "?"), platform.platform(), context.get("library_build_type", "?")))
print("| benchmark | PhysCam | VTK baseline | ratio |")
print("|---|---|---|---|")
print("\n".join(rows))
