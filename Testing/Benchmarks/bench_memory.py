"""The peak resident memory of single benchmarks of PhysCamBenchmarks, each
run alone in a process of its own (the input volume, made the same way for
every benchmark, included), as JSON: {benchmark: {"peak_bytes", "points"}}, or
{"error": why} for one that did not run.

  python Testing/Benchmarks/bench_memory.py BINARY OUT.json NAME...
"""
import json
import os
import subprocess
import sys
import tempfile


def peak_of(binary, name):
    with tempfile.NamedTemporaryFile(suffix=".json") as out:
        process = subprocess.Popen(
            [binary, "--benchmark_filter=^%s$" % name, "--benchmark_repetitions=1",
             "--benchmark_out=%s" % out.name, "--benchmark_out_format=json"],
            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        _, status, usage = os.wait4(process.pid, 0)
        process.returncode = os.waitstatus_to_exitcode(status)
        error = process.stderr.read().decode(errors="replace").strip()
        if process.returncode != 0:
            return {"error": "exit %d: %s" % (process.returncode, error[-200:])}
        with open(out.name) as f:
            runs = [b for b in json.load(f)["benchmarks"] if b.get("run_type") == "iteration"]
        if not runs:
            return {"error": "no such benchmark in this build"}
        if runs[0].get("error_occurred"):
            return {"error": runs[0].get("error_message", "skipped")}
        return {"peak_bytes": usage.ru_maxrss * 1024, "points": runs[0].get("points", 0)}


def main():
    binary, out, names = sys.argv[1], sys.argv[2], sys.argv[3:]
    result = {name: peak_of(binary, name) for name in names}
    for name, r in result.items():
        if "error" in r:
            print("%-50s not measured: %s" % (name, r["error"]))
        else:
            print("%-50s peak %.1f bytes a point" % (name, r["peak_bytes"] / max(1, r["points"])))
    with open(out, "w") as f:
        json.dump(result, f, indent=1)


if __name__ == "__main__":
    main()
