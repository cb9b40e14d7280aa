#!/usr/bin/env python3
# Lemma S1 of proofs/simplification.md on every marked entry of the split catalogue
# (its shards as arguments, e.g. catalog/v2/split/{boundary-*,crossings-boundary,edges-boundary,vertices-boundary-*}.json.gz):
# a singular node of interior label is an arc iff a partner is, iff it has arc partners on
# both sides; one of boundary label (>= 128) is an arc; counts the entries without arcs.
# Independent of the Rust check (catalog::simplify::check_marks): reads the marked texts.
import gzip, json, sys, re, collections
files = sys.argv[1:]
stats = collections.Counter()
for f in files:
    for line in gzip.open(f, 'rt'):
        line = line.strip().rstrip(',')
        if not line.startswith('{'): continue
        e = json.loads(line)
        t = e['signature']['text']; g = e['signature']['graph']
        toks = t.split()
        m = len(toks)//2
        rarcs = []; jarcs = []
        for i, tok in enumerate(toks):
            if i % 2 == 0:
                inner = tok[2:-1]
                rarcs.append([n.endswith('*') for n in inner.split(',') if n])
            else:
                if '*' in tok:
                    a = set(int(x) for x in tok.split('*')[1].split(','))
                else: a = set()
                jarcs.append(a)
        if not any(any(r) for r in rarcs) and not any(jarcs): stats['arcfree'] += 1
        stats['entries'] += 1
        for j in range(m):
            J = g['jacobi'][j]; lab = J['label']; s = J['singular']
            left = [rarcs[j][x] for x, r in enumerate(g['regular'][j]['right']) if r == s]
            right = [rarcs[(j+1)%m][x] for x, l in enumerate(g['regular'][(j+1)%m]['left']) if l == s]
            sarc = s in jarcs[j]
            if lab >= 128:
                stats['b_total'] += 1
                if not sarc: stats['b_singular_circle'] += 1; print('B circle', e['id'], t)
                stats['b_pattern', any(left), any(right), all(left) if left else None, all(right) if right else None] += 1
            else:
                stats['i_total'] += 1
                anyp = any(left) or any(right)
                if sarc != anyp: stats['i_mark_ne_or'] += 1; print('I1', e['id'], t) if stats['i_mark_ne_or'] < 5 else None
                if sarc and not (any(left) and any(right)): stats['i_arc_not_both'] += 1; print('I2', e['id'], t) if stats['i_arc_not_both']<5 else None
print(dict(stats))
