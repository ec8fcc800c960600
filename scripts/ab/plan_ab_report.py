import sys, statistics as st, json
rows = [l.split('\t') for l in open(sys.argv[1] + '/times.tsv').read().split('\n') if l]
d = {}
for s, side, rc, fe, op, ve in rows:
    d.setdefault(s, {})[side] = (int(rc), float(fe or 'nan'), float(op or 'nan'), float(ve or 'nan'))
seeds = [s for s in d if 'old' in d[s] and 'new' in d[s]]
print('seeds', len(seeds), 'success old', sum(d[s]['old'][0] == 0 for s in seeds), 'new', sum(d[s]['new'][0] == 0 for s in seeds))
for k, name in [(1, 'frontend'), (2, 'optimizer'), (3, 'verification')]:
    o = [d[s]['old'][k] for s in seeds]; n = [d[s]['new'][k] for s in seeds]
    r = [d[s]['new'][k] / d[s]['old'][k] for s in seeds if d[s]['old'][k] > 0]
    print(f'{name}: old {st.median(o)*1e3:.2f} ms new {st.median(n)*1e3:.2f} ms ratio {st.median(r):.3f}')
o = [sum(d[s]['old'][1:]) for s in seeds]; n = [sum(d[s]['new'][1:]) for s in seeds]
r = [a / b for a, b in zip(n, o)]
print(f'fe+opt+ver: old {st.median(o)*1e3:.2f} ms new {st.median(n)*1e3:.2f} ms ratio {st.median(r):.3f}')
