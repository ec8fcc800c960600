#!/usr/bin/python3
"""ab_report.py DIR: the tables of an ab_bench.sh run (kernel CPU medians and their ratio; Table I
per binary, and how many runs agree in status and every metric, timing columns aside)."""
import json,csv,glob,os,statistics,sys
d=sys.argv[1]
def kern(side):
    out={}
    for f in sorted(glob.glob(f"{d}/kernels_{side}_*.json")):
        try: j=json.load(open(f))
        except Exception: continue
        for b in j["benchmarks"]:
            out.setdefault(b["name"],[]).append(b["cpu_time"]* {"ns":1,"us":1e3,"ms":1e6}[b["time_unit"]])
    return out
o,n=kern("old"),kern("new")
print("| kernel | old CPU (median of rounds) | new CPU | new/old |\n|---|---|---|---|")
def fmt(ns):
    return f"{ns/1e6:.2f} ms" if ns>1e6 else (f"{ns/1e3:.2f} us" if ns>1e3 else f"{ns:.0f} ns")
for k in o:
    if k in n:
        a,b=statistics.median(o[k]),statistics.median(n[k])
        print(f"| `{k}` | {fmt(a)} | {fmt(b)} | {b/a:.2f} |")
def t1(side):
    rows={}; times={}
    for dd in sorted(glob.glob(f"{d}/table1_{side}_*")):
        for r in csv.DictReader(open(f"{dd}/table1.csv")):
            rows.setdefault(r["mode"],[]).append(r)
        for r in csv.DictReader(open(f"{dd}/table1_runs.csv")):
            times.setdefault(r["mode"],[]).append(float(r["planning_time_s"]))
    return rows,times
ro,to=t1("old"); rn,tn=t1("new")
print("\n| mode | old: verified, total cost, energy kJ, median plan ms | new: verified, total cost, energy kJ, median plan ms | plan time new/old |\n|---|---|---|---|")
for m in ro:
    a=ro[m][0]; b=rn[m][0]
    ma=statistics.median(to[m])*1e3; mb=statistics.median(tn[m])*1e3
    print(f"| {m} | {a['successes']}/{a['runs']}, {float(a['total_cost']):.2f}, {float(a['energy_kj']):.2f}, {ma:.1f} | {b['successes']}/{b['runs']}, {float(b['total_cost']):.2f}, {float(b['energy_kj']):.2f}, {mb:.1f} | {mb/ma:.2f} |")
# identical metrics?
for side_a,side_b in [("old","new")]:
    for ra,rb in zip(sorted(glob.glob(f"{d}/table1_old_*")),sorted(glob.glob(f"{d}/table1_new_*"))):
        A=[{k:v for k,v in r.items() if not k.endswith("_time_s")} for r in csv.DictReader(open(f"{ra}/table1_runs.csv"))]
        B=[{k:v for k,v in r.items() if not k.endswith("_time_s")} for r in csv.DictReader(open(f"{rb}/table1_runs.csv"))]
        same=sum(1 for x,y in zip(A,B) if x==y)
        print(f"\n{os.path.basename(ra)} vs {os.path.basename(rb)}: {same}/{len(A)} runs with identical status and metrics")
