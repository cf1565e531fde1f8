#!/usr/bin/env python3
"""The house rules of ARCHITECTURE.md, measured: the file-level import graph of the
pickarm crates (`use` paths and inline `crate::`/`super::` paths resolved to the file
that defines the item, through `pub use` re-exports; circles are its strongly connected
components), the folder-level arrows, files over 600 lines and functions over 80.

Usage, from the repository root:
    python3 tools/import_graph.py [-v] [--folders] [--sizes [--fns]] [--naive]
-v lists each circle's edges; --naive stops at the first module a path names (no
re-export following)."""
import os, re, sys
from collections import defaultdict

ROOT = os.environ.get('ROOT', os.getcwd()) + '/crates'
CRATES = {'pickarm_core': 'pickarm-core', 'pickarm_post': 'pickarm-post',
          'pickarm_cli': 'pickarm-cli', 'pickarm_py': 'pickarm-py'}
NAIVE = '--naive' in sys.argv

def strip(src):
    src = re.sub(r'//[^\n]*', '', src)
    src = re.sub(r'/\*.*?\*/', '', src, flags=re.S)
    src = re.sub(r'"(\\.|[^"\\])*"', '""', src)
    return src

def cut_tests(src):
    # drop #[cfg(test)] mod tests { ... }
    m = re.search(r'#\[cfg\(test\)\]\s*mod\s+\w+\s*\{', src)
    if not m:
        return src
    return src[:m.start()]

# module path -> file
modfile = {}
filemod = {}
for cr, d in CRATES.items():
    src = os.path.join(ROOT, d, 'src')
    for dp, _, fs in os.walk(src):
        for f in fs:
            if not f.endswith('.rs'):
                continue
            p = os.path.join(dp, f)
            rel = os.path.relpath(p, src)[:-3].split(os.sep)
            if rel[-1] in ('mod', 'lib', 'main'):
                rel = rel[:-1]
            if d == 'pickarm-cli' and rel and rel[0] == 'bin':
                continue
            mp = tuple([cr] + rel)
            modfile[mp] = p
            filemod[p] = mp

texts = {p: cut_tests(strip(open(p).read())) for p in filemod}

# item definitions and re-exports per module
defs = defaultdict(set)
reexp = defaultdict(dict)  # mod -> name -> full path tuple
ITEM = re.compile(r'^\s*(?:pub(?:\([^)]*\))?\s+)?(?:unsafe\s+|const\s+|async\s+)*(?:fn|struct|enum|trait|type|const|static|mod|macro_rules!)\s+(\w+)', re.M)

def use_trees(text):
    for m in re.finditer(r'(?:^|[;{}\s])(pub(?:\([^)]*\))?\s+)?use\s+([^;]+);', text):
        yield bool(m.group(1)), m.group(2)

def expand(tree, prefix=()):
    tree = tree.strip()
    if not tree:
        return
    m = re.match(r'^([\w:]*?)(?:::)?\{(.*)\}$', tree, re.S)
    if m and tree.endswith('}'):
        head = tuple(s for s in m.group(1).split('::') if s)
        body = m.group(2)
        depth, cur, parts = 0, '', []
        for ch in body:
            if ch == '{': depth += 1
            if ch == '}': depth -= 1
            if ch == ',' and depth == 0:
                parts.append(cur); cur = ''
            else:
                cur += ch
        parts.append(cur)
        for p in parts:
            yield from expand(p, prefix + head)
        return
    alias = None
    if ' as ' in tree:
        tree, alias = [s.strip() for s in tree.split(' as ')]
    segs = tuple(s for s in tree.split('::') if s)
    yield prefix + segs, alias

def absolute(mod, segs):
    if not segs:
        return None
    s0 = segs[0]
    if s0 == 'crate':
        return (mod[0],) + segs[1:]
    if s0 == 'self':
        return mod + segs[1:]
    if s0 == 'super':
        m = mod
        while segs and segs[0] == 'super':
            m = m[:-1]; segs = segs[1:]
        return m + segs
    if s0 in CRATES:
        return segs
    # relative to current module (child module)
    if mod + (s0,) in modfile:
        return mod + segs
    return None

for p, mp in filemod.items():
    t = texts[p]
    for name in ITEM.findall(t):
        defs[mp].add(name)
    for pub, tree in use_trees(t):
        if not pub:
            continue
        for segs, alias in expand(tree):
            a = absolute(mp, segs)
            if a is None:
                continue
            if segs[-1] == '*':
                continue
            reexp[mp][alias or segs[-1]] = a

def resolve(path, depth=0):
    """file defining the item at path"""
    # deepest module prefix
    for k in range(len(path), 0, -1):
        if path[:k] in modfile:
            mod = path[:k]
            rest = path[k:]
            if not rest or NAIVE or depth > 8:
                return modfile[mod]
            name = rest[0]
            if name in reexp[mod] and name not in defs[mod]:
                return resolve(reexp[mod][name], depth + 1)
            return modfile[mod]
    return None

edges = defaultdict(set)
INLINE = re.compile(r'\b((?:crate|super|self|pickarm_core|pickarm_post)(?:::\w+)+)')
for p, mp in filemod.items():
    t = texts[p]
    paths = []
    for pub, tree in use_trees(t):
        for segs, alias in expand(tree):
            if segs and segs[-1] == '*':
                segs = segs[:-1]
            paths.append(segs)
    body = re.sub(r'(?:^|[;{}\s])(pub(?:\([^)]*\))?\s+)?use\s+([^;]+);', ' ', t)
    for m in INLINE.finditer(body):
        paths.append(tuple(m.group(1).split('::')))
    for segs in paths:
        a = absolute(mp, segs)
        if a is None:
            continue
        f = resolve(a)
        if f and f != p:
            edges[p].add(f)

def short(p):
    return os.path.relpath(p, ROOT).replace('/src/', ':')

# Tarjan SCC
sys.setrecursionlimit(10000)
index = {}; low = {}; st = []; on = set(); sccs = []; c = [0]
def sc(v):
    index[v] = low[v] = c[0]; c[0] += 1; st.append(v); on.add(v)
    for w in edges[v]:
        if w not in index:
            sc(w); low[v] = min(low[v], low[w])
        elif w in on:
            low[v] = min(low[v], index[w])
    if low[v] == index[v]:
        comp = []
        while True:
            w = st.pop(); on.discard(w); comp.append(w)
            if w == v: break
        if len(comp) > 1:
            sccs.append(comp)
for v in filemod:
    if v not in index:
        sc(v)
print(f'{len(sccs)} circles')
for comp in sccs:
    print('  ', len(comp), sorted(short(x) for x in comp))
    if '-v' in sys.argv:
        cs = set(comp)
        for a in sorted(comp):
            for b in sorted(edges[a] & cs):
                print('       ', short(a), '->', short(b))

if '--folders' in sys.argv:
    fe = defaultdict(set)
    def folder(p):
        mp = filemod[p]
        return '::'.join(mp[:2]) if len(mp) > 1 else mp[0]
    for a in edges:
        for b in edges[a]:
            fa, fb = folder(a), folder(b)
            if fa != fb:
                fe[fa].add(fb)
    for k in sorted(fe):
        print(k, '->', sorted(fe[k]))

if '--sizes' in sys.argv:
    big = []
    for p in filemod:
        n = sum(1 for _ in open(p))
        if n > 600:
            big.append((n, short(p)))
    print(len(big), 'files > 600')
    for n, s in sorted(big, reverse=True):
        print('  ', n, s)
    fns = []
    for p in filemod:
        lines = open(p).read().split('\n')
        i = 0
        while i < len(lines):
            l = lines[i]
            if re.match(r'^\s*(pub(\([^)]*\))?\s+)?(const\s+)?(unsafe\s+)?fn\s+\w+', l):
                name = re.search(r'fn\s+(\w+)', l).group(1)
                ind = len(l) - len(l.lstrip())
                # find the closing brace at same indentation
                j = i
                while j < len(lines) and not lines[j].rstrip().endswith('{') and not lines[j].rstrip().endswith(';'):
                    j += 1
                if j < len(lines) and lines[j].rstrip().endswith(';'):
                    i = j + 1; continue
                k = j + 1
                while k < len(lines) and not (lines[k].startswith(' ' * ind + '}') and len(lines[k]) - len(lines[k].lstrip()) == ind):
                    k += 1
                n = k - i + 1
                if n > 80:
                    fns.append((n, short(p), name))
                i = j + 1
                continue
            i += 1
    print(len(fns), 'functions > 80')
    if '--fns' in sys.argv:
        for n, s, f in sorted(fns, reverse=True):
            print('  ', n, s, f)
