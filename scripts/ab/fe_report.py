import csv, sys, glob, statistics as st
out = sys.argv[1]
def rows(f): return list(csv.DictReader(open(f)))
for L in (20, 40, 80):
    for side in ('old', 'new'):
        meds, ident = [], []
        for f in sorted(glob.glob(f'{out}/{side}_{L}_*/frontends.csv')):
            rs = rows(f); meds.append(st.median(float(r['time_s']) for r in rs) * 1e3)
        print(L, side, 'medians ms', ' / '.join(f'{m:.2f}' for m in meds))
    o = rows(sorted(glob.glob(f'{out}/old_{L}_*/frontends.csv'))[0]); n = rows(sorted(glob.glob(f'{out}/new_{L}_*/frontends.csv'))[0])
    keys = [k for k in o[0] if k != 'time_s']
    same = all(a[k] == b[k] for a, b in zip(o, n) for k in keys) and len(o) == len(n)
    print(L, 'identical except time_s:', same, 'verified', sum(r['verified'] == '1' for r in n), 'within', sum(r['within_limits'] == '1' for r in n),
          'median nodes', st.median(int(r['nodes']) for r in n))
    # per-seed paired ratio over rounds (median of new/old per seed, then median)
    ratios = []
    for r in sorted(glob.glob(f'{out}/old_{L}_*')):
        k = r.rsplit('_', 1)[1]
        a = rows(f'{r}/frontends.csv'); b = rows(f'{out}/new_{L}_{k}/frontends.csv')
        ratios += [float(y['time_s']) / float(x['time_s']) for x, y in zip(a, b)]
    print(L, 'median per-seed ratio new/old', f'{st.median(ratios):.3f}')
