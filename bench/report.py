"""Turns bench/run.sh's JSON results into one table and BENCHMARKS.md.

usage: report.py RESULTS_DIR BENCHMARKS.md scaling.png   (run by bench/run.sh)
"""
import json
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

res, md_path, png_path = sys.argv[1:4]


def load(name):
    path = os.path.join(res, name)
    if not os.path.exists(path):
        return {}
    out = {}
    for b in json.load(open(path))["benchmarks"]:
        out[b["name"].split("/min_time")[0].replace("/real_time", "")] = b
    return out


def ms(b):
    unit = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b["time_unit"]]
    return b["real_time"] * unit, b["cpu_time"] * unit


def context(name):
    path = os.path.join(res, name)
    return json.load(open(path)).get("context", {}) if os.path.exists(path) else {}


runs = {tag: {**load(f"kernel_{tag}.json"), **load(f"footprint_{tag}.json")}
        for tag in ("baseline", "native")}
levels = {tag: context(f"kernel_{tag}.json").get("heron_simd", "?") for tag in runs}
runs = {k: v for k, v in runs.items() if v}
rows = []
for tag, r in runs.items():
    for name, b in r.items():
        real, cpu = ms(b)
        rate = b.get("evals", b.get("observers", ""))
        unit = "evals/s" if "evals" in b else ("observers/s" if "observers" in b else "")
        rows.append((tag, name, real, cpu, rate, unit))

table = ["| build | benchmark | wall ms | CPU ms | rate | unit |", "|---|---|---|---|---|---|"]
for tag, name, real, cpu, rate, unit in rows:
    rate_s = f"{rate:.4g}" if rate != "" else ""
    table.append(f"| {tag} | {name} | {real:.4g} | {cpu:.4g} | {rate_s} | {unit} |")
print("\n".join(table))


def get(r, name, key="observers"):
    return r.get(name, {}).get(key)


lines = []
for tag, r in runs.items():
    e1, e2 = get(r, "BM_Footprint/mode:0/threads:1"), get(r, "BM_Footprint/mode:0/threads:2")
    h1, h2 = get(r, "BM_Footprint/mode:1/threads:1"), get(r, "BM_Footprint/mode:1/threads:2")
    hk, bk = get(r, "BM_Heron1Kernel"), get(r, "BM_Heron1Baseline")
    ev = get(r, "BM_SourceTimeKernel/K:10/N:512", "evals")
    lines.append(f"- **{tag} build** (kernels: {levels.get(tag, '?')} level):")
    if e1 and e2:
        lines.append(f"  - 2 threads / 1 thread, exact mode (wall time): {e2 / e1:.2f}")
    if h1 and h2:
        lines.append(f"  - 2 threads / 1 thread, heron1 mode (wall time): {h2 / h1:.2f}")
    if hk and bk:
        lines.append(f"  - heron1 kernel / C++ re-implementation of the 1969 algorithm (not the listing; "
                     f"see the 1969 program's section), one thread, per observer (CPU time): {hk / bk:.1f}x")
    if h1 and get(r, "BM_Heron1BaselineGrid"):
        lines.append(f"  - heron1 end to end (100 x 100 grid) / the C++ re-implementation on 100 grid observers (wall): "
                     f"{h1 / get(r, 'BM_Heron1BaselineGrid'):.1f}x")
    if ev:
        lines.append(f"  - exact-mode kernel: {ev:.3g} evaluations per second per core, K = 10, double")
    ks = [(int(n.split("K:")[1].split("/")[0]), b["cpu_time"]) for n, b in r.items()
          if n.startswith("BM_SourceTimeKernel/") and n.endswith("N:512")]
    ks.sort()
    if len(ks) >= 2:
        (k0, t0), (k1, t1) = ks[0], ks[-1]
        evals = 7 * 512
        per_h = (t1 - t0) / (k1 - k0) / evals * 1e9 / {"ns": 1e9, "us": 1e6, "ms": 1e3}[
            r[f"BM_SourceTimeKernel/K:{k1}/N:512"]["time_unit"]]
        base = t0 / evals * 1e9 / {"ns": 1e9, "us": 1e6, "ms": 1e3}[
            r[f"BM_SourceTimeKernel/K:{k0}/N:512"]["time_unit"]]
        lines.append(f"  - exact mode's cost per harmonic: {per_h:.3g} ns per evaluation per harmonic on top "
                     f"of {base:.3g} ns per evaluation at K = {k0} (fixed table, K = {k0}..{k1})")

# The kernels at each instruction-set level (default build, HERON_SIMD=level).
simd_rows = ["| level | exact kernel, evals/s/core (K = 10, N = 512) | heron1 kernel, us/observer | "
             "C++ 1969 algorithm, ms/observer | heron1 / C++ 1969 algorithm |", "|---|---|---|---|---|"]
for level in ("sse2", "avx2", "avx512"):
    r = load(f"kernel_simd_{level}.json")
    if not r:
        continue
    ev = get(r, "BM_SourceTimeKernel/K:10/N:512", "evals")
    hk, bk = r.get("BM_Heron1Kernel"), r.get("BM_Heron1Baseline")
    h_us = ms(hk)[1] * 1e3 if hk else float("nan")
    b_ms = ms(bk)[1] if bk else float("nan")
    simd_rows.append(f"| {level} | {ev:.3g} | {h_us:.3g} | {b_ms:.3g} | {b_ms * 1e3 / h_us:.1f}x |")

# Sweeps and the plot (baseline build).
r = runs.get("baseline", next(iter(runs.values())))
sweeps = {}
for name, b in r.items():
    for prefix, key in (("BM_SweepObservers", "J"), ("BM_SweepHarmonics", "K"),
                        ("BM_SweepStations", "stations"), ("BM_SweepBlades", "blades")):
        if name.startswith(prefix + "/"):
            parts = dict(p.split(":") for p in name.split("/")[1:])
            mode = "exact" if parts.get("mode", "0") == "0" else "heron1"
            x = int(parts[key])
            J = x if key == "J" else 400
            sweeps.setdefault((prefix, mode), []).append((x, ms(b)[1] / J))
fig, axes = plt.subplots(1, 4, figsize=(16, 4))
sweep_lines = []
for ax, (prefix, label) in zip(axes, (("BM_SweepObservers", "observers"), ("BM_SweepHarmonics", "harmonics K"),
                                      ("BM_SweepStations", "stations"), ("BM_SweepBlades", "blades"))):
    for mode in ("exact", "heron1"):
        pts = sorted(sweeps.get((prefix, mode), []))
        if not pts:
            continue
        xs, ys = [p[0] for p in pts], [p[1] * 1e3 for p in pts]
        ax.plot(xs, ys, "o-", label=mode)
        total = [p[1] * (p[0] if prefix == "BM_SweepObservers" else 1) for p in pts]
        desc = ", ".join(f"{x}: {y:.3g}" for x, y in zip(xs, ys))
        sweep_lines.append(f"- {label}, {mode}: CPU us per observer = {desc}")
    ax.set_xlabel(label)
    ax.set_ylabel("CPU time per observer (us)")
    ax.set_xscale("log" if prefix == "BM_SweepObservers" else "linear")
    ax.grid(True, alpha=0.3)
    ax.legend()
fig.suptitle("HERON Phase II cost, H-34 case, one thread (bench/run.sh)")
fig.tight_layout()
fig.savefig(png_path, dpi=90)

ratio_path = os.path.join(res, "thread_ratio.txt")
thread_ratio = open(ratio_path).read().strip() if os.path.exists(ratio_path) else "not run"
machine = open(os.path.join(res, "machine.txt")).read().strip()
memory = open(os.path.join(res, "memory.txt")).read().strip() if os.path.exists(os.path.join(res, "memory.txt")) else "not run"
md = f"""# HERON benchmarks

Generated by `bash bench/run.sh` (add `--native` for the `-march=native`
build). Do not edit by hand: the numbers below are from one run.

## Method

- Google Benchmark programs in `bench/` (built with `-DHERON_BUILD_BENCH=ON`,
  Release, `-O3`). The "baseline" build is the default build: x86-64 code,
  with Phase II's kernels compiled for the sse2, avx2 and avx512 levels and
  the best level the CPU has chosen at run time (bitwise identical results;
  `HERON_SIMD` forces a level, as the per-level table does). The "native"
  build adds `HERON_NATIVE=ON` (`-march=native`, one "native" kernel level
  with FMA contraction: fastest here, last bits differ).
- `BM_SourceTimeKernel/K/N`: exact mode's kernel (SourceTimeSpectrum) on the
  H-34 table (7 stations, N samples per revolution) at the observers of the
  100 x 100 grid in turn, one thread. One evaluation = one blade station
  sample at one observer; the rate uses CPU time (per core).
- `BM_Footprint/mode/threads`: `EvaluateFootprint` (Phase I + Phase II) on the
  H-34 case (configs/h151.deck), 100 x 100 ground grid at 20 ft centred under
  the hub, Z = 0; mode 0 = exact with 10 harmonics (automatic samples), 1 =
  heron1. UseRealTime: the rate is observers per second of wall time.
- `BM_Heron1Kernel` vs `BM_Heron1Baseline`: heron1 mode's kernel against
  `bench/heron1_1969_baseline.cpp`, a C++ re-implementation of the listing's
  algorithm with the corrected physics (fixed-point retarded time, every
  quantity Fourier-synthesised at every iteration, no tables; same C, S as
  heron1 mode to 1e-9, checked by `tests/physics/heron1_baseline_test.cpp`),
  per observer, one thread. It is 2-2.7 times slower than the 1969 program
  itself compiled, so it is not the baseline: heron1 mode against the
  compiled listing (`bench/heron1-1969/`) is measured by
  `bash bench/heron1-baseline.sh`, in the hand-measured section below.
- `BM_PhaseOne/mode`: the Phase I calls EvaluateFootprint makes (exact: the
  finest table and its four subsampled levels; heron1: coefficients and the
  limit-scan table).
- Sweeps (one thread, CPU time per observer): observers J = 100..10^4 (grid
  rows), harmonics K = 1..40, stations 1..28, blades 2..8 (thrust per blade
  scaled by 4 / B; heron1 M = 9 B), the last three on a 20 x 20 grid at 100 ft.
- Peak memory: `bench/memory_probe 1000 1000 exact` (VmHWM and ru_maxrss of the
  process) -- what the library call EvaluateFootprint holds, i.e. the whole
  result in memory (`heron run` streams blocks of 32,768 observers instead;
  its peak is in the hand-measured section below).
- The machine is shared: other work may run at the same time, so wall times
  (and the thread ratios) are noisier than CPU times. The load average is
  printed below.

## Machine

```
{machine}
```

## Results

{chr(10).join(table)}

## Ratios (from this run)

{chr(10).join(lines)}

## 2 threads / 1 thread, alternating pairs (baseline build)

`bench/thread_ratio`: EvaluateFootprint on the 100 x 100 grid, 1 thread
then 2, repeated; the ratio of each pair, then the median.
On this shared machine single benchmarks drift between a fast and a slow
phase for seconds at a time; a pair sees one phase.

```
{thread_ratio}
```

## The kernels at each instruction-set level (baseline build, one thread)

{chr(10).join(simd_rows)}

## How the cost grows (baseline build, one thread)

{chr(10).join(sweep_lines)}

Reading the sweeps: exact mode's cost per observer at small J includes
Phase I (BM_PhaseOne, about 20 ms CPU) spread over J observers; beyond about
3000 observers it is flat, so Phase II is linear in the observers (each
observer is computed alone); heron1 mode is flat over the whole range.
Stations: about linear in both modes (one table row, or one retarded-time
chain, per station). Exact mode in K and B: the kernel cost per sample is
linear in K (the cost per harmonic above); with the automatic sample count
the number of samples follows the bandwidth K B + input harmonics in powers
of two, hence the steps. heron1 mode is linear in B (M = 9 B chains).
Wall-time thread ratios are only meaningful when the load average above is
below 2 (the machine is shared); the CPU ms column of a threaded run is the
main thread's only.

heron1 mode's kernel (src/acoustics/simd/kernels.cpp, Heron1History): the
M / B x B (sample, blade) retarded-time chains of an observer iterate in
lock step, one chain per lane (2 lanes at sse2, 4 at avx2, 8 at avx512),
two vectors at a time, each lane with its own harmonic count and stopping
rule (the listing's), in azimuth order; cos and sin of the azimuth are
carried along the chain and turned by small-angle polynomials; the series
are rotated into fixed axes, with their azimuth rates, once in Phase I
(Heron1FixedAxes). Phase II tasks take 8 observers (grain; HERON_GRAIN
overrides it for measuring), with per-thread scratch.

![scaling](bench/scaling.png)

## Peak memory, 1000 x 1000 grid, exact mode

```
{memory}
```
"""
# Sections measured by hand (quiet-machine checks, MPI) follow this marker in
# BENCHMARKS.md; they are kept when the generated part is rewritten.
MARKER = "<!-- measured by hand below: kept by bench/report.py -->"
if os.path.exists(md_path):
    old = open(md_path).read()
    if MARKER in old:
        md = md.rstrip("\n") + "\n\n" + old[old.index(MARKER):]
open(md_path, "w").write(md)
