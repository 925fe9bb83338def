# -----------------------------------------------------------------------------
# scaledMPPICFoam: a reader of ASCII OpenFOAM fields (internal fields of
# vol/surface fields, lagrangian fields, positions) and the time folders of a
# case, for our scripts and tests.
# Standard library only. License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import os
import re
import sys

_num = r'[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?'


def _strip_comments(text):
    text = re.sub(r'/\*.*?\*/', '', text, flags=re.S)
    return re.sub(r'//[^\n]*', '', text)


def _parse_values(body):
    """Values of a list body: scalars, or tuples for vectors."""
    if '(' in body:
        return [tuple(float(x) for x in t.split())
                for t in re.findall(r'\(([^()]*)\)', body)]
    return [float(x) for x in body.split()]


def _parse_list(text, pos):
    """Parse 'N ( ... )' or 'N{v}' at text[pos:]; return values."""
    m = re.compile(r'\s*(\d+)\s*([({])').match(text, pos)
    if not m:
        raise ValueError('no list at %d' % pos)
    n = int(m.group(1))
    if m.group(2) == '{':
        end = text.index('}', m.end())
        v = _parse_values(text[m.end():end])
        return v*n if v else []
    depth, i = 1, m.end()
    while depth:
        c = text[i]
        depth += (c == '(') - (c == ')')
        i += 1
    vals = _parse_values(text[m.end():i - 1])
    if len(vals) != n:
        raise ValueError('list of %d read as %d values' % (n, len(vals)))
    return vals


def read_internal(path, ncells=None):
    """The internal field of an ASCII vol/surface field, as a list."""
    text = _strip_comments(open(path).read())
    m = re.search(r'internalField\s+uniform\s+(\([^)]*\)|' + _num + r')\s*;',
                  text)
    if m:
        v = _parse_values(m.group(1))
        return v*(ncells or 1)
    m = re.search(r'internalField\s+nonuniform\s+List<\w+>', text)
    if not m:
        raise ValueError('no internalField in ' + path)
    return _parse_list(text, m.end())


def read_cloud_field(path):
    """An ASCII lagrangian field (the list after the FoamFile header)."""
    text = _strip_comments(open(path).read())
    m = re.search(r'FoamFile\s*\{[^}]*\}', text)
    return _parse_list(text, m.end() if m else 0)


def read_positions(path):
    """Parcel positions of a lagrangian 'positions' file: (x, y, z)."""
    text = _strip_comments(open(path).read())
    m = re.search(r'FoamFile\s*\{[^}]*\}', text)
    pos = m.end() if m else 0
    m = re.compile(r'\s*(\d+)\s*\(').match(text, pos)
    n = int(m.group(1))
    rows = re.findall(r'\(\s*(' + _num + r')\s+(' + _num + r')\s+(' + _num
                      + r')\s*\)', text[m.end():])
    assert len(rows) == n, 'positions: %d of %d read' % (len(rows), n)
    return [tuple(float(x) for x in r) for r in rows]


def flat(values):
    out = []
    for v in values:
        out.extend(v if isinstance(v, tuple) else (v,))
    return out


def max_rel_diff(a, b):
    """max|a - b| / max|a|: the difference relative to the field's scale."""
    fa, fb = flat(a), flat(b)
    assert len(fa) == len(fb), 'sizes differ: %d and %d' % (len(fa), len(fb))
    scale = max([abs(x) for x in fa] + [1e-300])
    return max([abs(x - y) for x, y in zip(fa, fb)] + [0.0])/scale




def grid_indices(C, x0, y0, width, height, nx, ny):
    """Column and row of each cell of a structured nx x ny grid from its
    centre (robust to round-off in the coordinates)."""
    ix = [min(nx - 1, max(0, int((c[0] - x0)/width*nx))) for c in C]
    iy = [min(ny - 1, max(0, int((c[1] - y0)/height*ny))) for c in C]
    return ix, iy


def dict_number(path, key):
    """The number of a top-level entry 'key value;' of a dictionary file
    (ValueError naming the key and file if there is none)."""
    m = re.search(r'^\s*' + key + r'\s+([-+0-9.eE]+)\s*;', open(path).read(),
                  re.M)
    if not m:
        raise ValueError('%s missing in %s' % (key, path))
    return float(m.group(1))


def case_setting(case, key):
    """A number of a case's system/caseSettings (exits naming a missing key)."""
    try:
        return dict_number(os.path.join(case, 'system', 'caseSettings'), key)
    except ValueError:
        sys.exit('%s: %s missing in %s/system/caseSettings'
                 % (os.path.basename(sys.argv[0]), key, case))


def time_dirs(case, t0=None, t1=None):
    """Names of the case's time folders with t0 <= t <= t1, in time order
    (a folder whose name is not a number, e.g. <time>.incomplete, is not a
    time)."""
    out = []
    for name in os.listdir(case):
        try:
            t = float(name)
        except ValueError:
            continue
        if (t0 is None or t >= t0 - 1e-9) and (t1 is None or t <= t1 + 1e-9):
            out.append((t, name))
    return [n for _, n in sorted(out)]
