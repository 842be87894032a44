import json, subprocess, sys, math, os
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from toroid import solve
P = os.environ.get('PENDULAR', 'build/release/bin/pendular')
cases = []
for ratio in [1, 2, 5, 10]:
    for th in [0, 30, 60, 89, 89.9]:
        for S in [1.0, 2e4, 7e5, 1e8, 1e9]:
            cases.append((1e-5, ratio*1e-5, S, 0.073, th))
fr = [0, 0.25, 0.5, 0.9, 0.999, 0.999999]
worst = {}
for model, extra in [('toroidal', []), ('tabulated', [])]:
    wf = wr = 0; wcase = None
    for (R1, R2, S, T, th) in cases:
        Drup, _ = solve(R1, R2, S, T, th, [])
        gaps = [f*Drup for f in fr]
        _, pts = solve(R1, R2, S, T, th, gaps)
        cmd = [P, 'bridge', '--model', model, '--r1', repr(R1), '--r2', repr(R2), '--suction', repr(S),
               '--tension', repr(T), '--theta', repr(th), '--json'] + sum([['--gap', repr(g)] for g in gaps], []) + extra
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
        if r.returncode != 0:
            print('FAIL', model, R1, R2, S, th, r.returncode, r.stderr.strip()[:300]); continue
        d = json.loads(r.stdout)
        er = abs(d['rupture_distance']/Drup - 1)
        ef = 0; bad = []
        for p, q in zip(d['points'], pts):
            if q[1] is None or isinstance(q[1], str): continue
            if not p['bridge']: bad.append(('nobridge', p['gap']/Drup)); continue
            if not math.isfinite(p['force']): bad.append(('nonfinite', p['gap'])); continue
            e = abs(p['force']/q[1] - 1); ef = max(ef, e)
        if bad: print('BAD', model, R1, R2, S, th, bad)
        if ef > wf: wf = ef; wcase = (R2/R1, S, th)
        wr = max(wr, er)
        if ef > 1e-6 or er > 1e-6: print('%s ratio %g S %g th %g: rupture err %.2e force err %.2e' % (model, R2/R1, S, th, er, ef))
    print('== %s worst force err %.3e at %s, worst rupture err %.3e' % (model, wf, wcase, wr))
