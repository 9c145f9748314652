#!/usr/bin/python3
"""Markdown table of the static runs (conv2.txt: notch ends at -+(a -+ 1e-4 dx))."""
import re
rows = {}
for l in open('conv2.txt'):
    if l.startswith('check') or '|' not in l: continue
    head, s = l.split('|', 1)
    h = head.split()
    if len(h) < 8: continue
    tip, m, r, na, nat, it, t, nb = h
    ratio = float(re.search(r'ratio ([0-9.]+)', s).group(1))
    area, two_a = map(float, re.search(r'area ([0-9.e+-]+) vs ([0-9.e+-]+)', s).groups())
    rows[(int(m), int(r), tip)] = dict(na=int(na), n=int(nat), it=int(it), t=float(t), nb=int(nb),
                                       err=100 * (ratio - 1), aerr=100 * (area / two_a - 1))
orig = {}
for l in open('conv.txt'):    # the given deck (ends exactly at -+a)
    h = l.split('|')[0].split(); s2 = l.split('|', 1)[1]
    orig[(int(h[0]), int(h[1]))] = 100 * (float(re.search(r'ratio ([0-9.]+)', s2).group(1)) - 1)
stiff = {3: 0.956753, 4: 0.984823, 5: 0.982955}
print('| m | a/delta | na | particles | V/V_exact - 1, ends out (%) | ends in (%) | mean (%) | given deck, ends at -+a (%) | 1/(lattice stiffness) - 1 (%) | wetted length / 2a - 1, out / in (%) | notch bonds out / in | iterations out / in | wall time out / in (s) |')
print('|---|---|---|---|---|---|---|---|---|---|---|---|---|')
for m in (3, 4, 5):
    for r in (3, 4, 6, 8):
        o, i = rows.get((m, r, '-1e-4')), rows.get((m, r, '1e-4'))
        if not o or not i: continue
        print(f"| {m} | {r} | {o['na']} | {o['n']} | {o['err']:+.2f} | {i['err']:+.2f} | {0.5*(o['err']+i['err']):+.2f} | {orig[(m, r)]:+.2f} | {100*(1/stiff[m]-1):+.2f} | {o['aerr']:+.2f} / {i['aerr']:+.2f} | {o['nb']} / {i['nb']} | {o['it']} / {i['it']} | {o['t']:.1f} / {i['t']:.1f} |")
