# -----------------------------------------------------------------------------
# scaledmppic.foamio: readers of what OpenFOAM writes - fields (internal
# fields of vol/surface fields and lagrangian fields, ASCII or binary),
# ASCII positions, dictionaries' numbers, the time folders of a case - and
# of what function objects write under postProcessing/ (OpenFOAM's writeFile
# tables, the divergence guard's verdict).
# Standard library only. License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import os
import re
import struct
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


# components of the value types of binary lists, and their struct codes
_COMPONENTS = {'scalar': 1, 'vector': 3, 'sphericalTensor': 1,
               'symmTensor': 6, 'tensor': 9, 'label': 1}


def _binary_header(data, path):
    """Whether a file's FoamFile header says format binary; checks that its
    arch is the one we decode (little-endian, 32-bit labels, 64-bit
    scalars: OpenFOAM's default build)."""
    m = re.search(rb'FoamFile\s*\{([^}]*)\}', data)
    if not m or not re.search(rb'format\s+binary\s*;', m.group(1)):
        return False
    arch = re.search(rb'arch\s+"([^"]*)"', m.group(1))
    if arch and arch.group(1) != b'LSB;label=32;scalar=64':
        raise ValueError('%s: binary arch %s; only LSB;label=32;scalar=64 is '
                         'read' % (path, arch.group(1).decode()))
    return True


def _binary_list(data, pos, kind, path):
    """A binary list 'N(<bytes>)' (or 'N{<bytes>}', uniform) of value type
    kind at data[pos:]."""
    # (line comments, such as OpenFOAM's separator line, may come first)
    m = re.compile(rb'(?:\s*//[^\n]*\n)*\s*(\d+)\s*([({])').match(data, pos)
    if not m:
        raise ValueError('%s: no list at byte %d' % (path, pos))
    n, ncomp = int(m.group(1)), _COMPONENTS[kind]
    code, size = ('i', 4) if kind == 'label' else ('d', 8)
    count = ncomp*(1 if m.group(2) == b'{' else n)
    end = m.end() + size*count
    if data[end:end + 1] not in (b')', b'}'):
        raise ValueError('%s: binary list of %d %s not closed where expected'
                         % (path, n, kind))
    vals = struct.unpack('<%d%s' % (count, code), data[m.end():end])
    if m.group(2) == b'{':
        vals = vals*n
    if ncomp == 1:
        return [float(v) for v in vals]
    return [tuple(vals[i:i + ncomp]) for i in range(0, len(vals), ncomp)]


def read_internal(path, ncells=None):
    """The internal field of a vol/surface field (ASCII or binary), as a
    list: floats, or tuples for vectors and tensors."""
    data = open(path, 'rb').read()
    if _binary_header(data, path):
        m = re.search(rb'internalField\s+uniform\s', data)
        if not m:
            m = re.search(rb'internalField\s+nonuniform\s+List<(\w+)>', data)
            if not m:
                raise ValueError('no internalField in ' + path)
            return _binary_list(data, m.end(), m.group(1).decode(), path)
    text = _strip_comments(data.decode('latin-1'))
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
    """A lagrangian field, ASCII or binary (the list after the FoamFile
    header; its class, e.g. scalarField or vectorField, gives the type)."""
    data = open(path, 'rb').read()
    if _binary_header(data, path):
        m = re.search(rb'FoamFile\s*\{([^}]*)\}', data)
        cls = re.search(rb'class\s+(\w+?)Field\s*;', m.group(1))
        kind = cls.group(1).decode() if cls else 'scalar'
        return _binary_list(data, m.end(), kind, path)
    text = _strip_comments(data.decode('latin-1'))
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


def variant_setting(case, variant, key):
    """A number of the variant dictionary (quick, full) of a case's
    system/caseSettings, or None when the variant does not set it (it keeps
    the case's own)."""
    text = open(os.path.join(case, 'system', 'caseSettings')).read()
    m = re.search(r'(?ms)^%s\b[^{;]*\{(.*?)^\}' % re.escape(variant), text)
    if not m:
        sys.exit('%s: no %s variant in %s/system/caseSettings'
                 % (os.path.basename(sys.argv[0]), variant, case))
    n = re.search(r'(?m)^\s*%s\s+([-+0-9.eE]+)\s*;' % re.escape(key),
                  m.group(1))
    return float(n.group(1)) if n else None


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


# ------------------------------------------------- postProcessing/ output
def _start_folders(case, name):
    """The start-time folders of function object <name>, oldest first."""
    base = os.path.join(case, 'postProcessing', name)
    if not os.path.isdir(base):
        return []
    starts = []
    for d in os.listdir(base):
        try:
            starts.append((float(d), d))
        except ValueError:
            continue
    return [os.path.join(base, d) for _, d in sorted(starts)]


def read_dat_parts(case, name):
    """The tables a function object (OpenFOAM's writeFile) wrote under
    postProcessing/<name>/<startTime>/*.dat, one per run part (a restart
    starts a folder of its own; a second start from the same time writes
    <file>_<time>.dat beside the first), oldest first: a list of dicts
    {column: list of floats}, with the column names of the last header
    comment line."""
    parts = []
    for folder in _start_folders(case, name):
        files = sorted((f for f in os.listdir(folder) if f.endswith('.dat')),
                       key=lambda f: os.path.getmtime(os.path.join(folder, f)))
        for f in files:
            names, rows = None, []
            for line in open(os.path.join(folder, f)):
                if line.startswith('#'):
                    names = line[1:].split()
                elif line.strip():
                    rows.append([float(x) for x in line.split()])
            if names is None:
                continue
            # a run killed while writing leaves a short last row: drop it
            if rows and len(rows[-1]) < len(names):
                rows.pop()
            cols = {k: [r[i] for r in rows] for i, k in enumerate(names)}
            parts.append(cols)
    return parts


def cumulative_over_parts(case, name, column):
    """(total, simulated seconds) of a cumulative column of a function
    object's table (timeInfo's cpuTime, bedMonitor's wallTime) over a run's
    parts: each part counts from zero, so its last figure counts once; the
    simulated seconds are those of the parts that have the column (a part
    starts one step before its first row)."""
    total = simulated = 0.0
    for part in read_dat_parts(case, name):
        t = part.get('Time', [])
        if not part.get(column):
            continue
        total += part[column][-1]
        if len(t) > 1:
            simulated += t[-1] - (t[0] - (t[1] - t[0]))
    return total, simulated


def read_dat(case, name):
    """The rows of all run parts of read_dat_parts joined into one table,
    a later part replacing the rows from its start time on."""
    out = None
    for part in read_dat_parts(case, name):
        if out is None:
            out = {k: list(v) for k, v in part.items()}
            continue
        t0 = part['Time'][0] if part['Time'] else float('inf')
        keep = [i for i, t in enumerate(out['Time']) if t < t0 - 1e-12]
        out = {k: [out[k][i] for i in keep] + part.get(k, [])
               for k in out}
    return out or {}


def read_verdict(case, name='divergenceGuard'):
    """The verdict the divergence guard wrote for the last run part
    (postProcessing/<name>/<startTime>/verdict), as a dict of strings, or
    None if that part left none (killed or crashed)."""
    folders = _start_folders(case, name)
    if not folders:
        return None
    path = os.path.join(folders[-1], 'verdict')
    if not os.path.exists(path):
        return None
    text = _strip_comments(open(path).read())
    out = {}
    for m in re.finditer(r'(\w+)\s+("(?:[^"\\]|\\.)*"|[^;]*);', text):
        value = m.group(2).strip()
        if value.startswith('"'):
            value = value[1:-1].replace('\\"', '"')
        out[m.group(1)] = value
    return out


def particle_diameter(case):
    """d_p of the initial bed's injection (constant/cloudProperties: its
    fixedValue size distribution; ValueError naming the file without it)."""
    path = os.path.join(case, 'constant', 'cloudProperties')
    m = re.search(r'fixedValueDistribution\s*\{\s*value\s+([-+0-9.eE]+)\s*;',
                  open(path).read())
    if not m:
        raise ValueError('%s: no fixedValueDistribution value (d_p)' % path)
    return float(m.group(1))
