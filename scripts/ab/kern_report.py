import json, sys, glob, statistics as st
out = sys.argv[1]
def load(side):
    runs = []
    for f in sorted(glob.glob(f'{out}/{side}_*.json')):
        d = json.load(open(f)); runs.append({b['name']: b for b in d['benchmarks']})
    return runs
old, new = load('old'), load('new')
def val(b):
    if 'ns_per_piece' in b: return b['ns_per_piece'] * 1e9 if b['ns_per_piece'] < 1e-3 else b['ns_per_piece'], 'ns/piece'
    return b['cpu_time'], b['time_unit'] + ' CPU'
for name in old[0]:
    o = [val(r[name])[0] for r in old if name in r]; n = [val(r[name])[0] for r in new if name in r]
    ratios = [b / a for a, b in zip(o, n)]
    print(f'| {name} | {min(o):.1f} | {min(n):.1f} | {st.median(ratios):.3f} ({min(ratios):.3f}-{max(ratios):.3f}) | {val(old[0][name])[1]} |')
