# -----------------------------------------------------------------------------
# scaledMPPICFoam: where a solver run spends its time, from `perf script`
# call stacks (validation/profileBreakdown uses it; tests check it).
#
# Each sample is a call stack (leaf first). It goes to the first phase, in
# the order of PHASES, that any of its frames belongs to: a malloc called
# from the dual averaging is averaging, the drag evaluated inside a parcel's
# move is drag, not tracking. Samples with no known frame are "other"; in
# the stock solver's stripped binary the cloud templates have no symbols, so
# there part of the cloud's work can only be counted as "unresolved".
# Separately, "allocation" counts the time-loop samples whose leaf is the
# allocator or a block copy, whatever phase they belong to.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import re

PHASES = [
    ('start-up and output', [
        r'\b_dl_', r'\bdl_main\b', r'Foam::Time::Time\b', r'fvMesh::fvMesh\b',
        r'polyMesh::polyMesh\b', r'ManualInjection', r'InjectionModel',
        r'particle::locate\b', r'indexedOctree', r'treeDataCell',
        r'regIOobject::write', r'Foam::Ostream', r'OFstream', r'IFstream',
        r'Foam::ISstream', r'Foam::IOobject::']),
    ('averaging', [r'AveragingMethod', r'dualMeshVolumes']),
    ('packing', [r'PackingModel', r'ParticleStressModel',
                 r'CorrectionLimitingMethod']),
    ('drag and forces', [r'ParticleForce', r'DragForce', r'EMMSBubbling',
                         r'HdModel', r'\binterpolationCell', r'forceSuSp']),
    ('tracking', [r'\bparticle::', r'KinematicParcel<.*>::move',
                  r'MPPICParcel<.*>::move', r'Cloud<.*>::move\b',
                  r'\btetIndices::', r'polyMeshTetDecomposition']),
    ('gas solve', [r'lduMatrix', r'fvMatrix', r'GAMG', r'Smoother\b',
                   r'\bfvc::', r'\bfvm::', r'\bfv::', r'surfaceInterpolation',
                   r'smoothSolver', r'\bPCG\b', r'PBiCG', r'fvPatchField',
                   r'correctBoundaryConditions']),
]
STARTUP = PHASES[0][0]
UNRESOLVED = 'unresolved'
OTHER = 'other'
CATEGORIES = [p for p, _ in PHASES] + [UNRESOLVED, OTHER]

ALLOCATION = re.compile(
    r'^(malloc|_int_malloc|_int_free|cfree|free|__libc_malloc|__libc_free|'
    r'malloc_consolidate|operator new|operator delete|'
    r'__memmove\w*|__memcpy\w*|__memset\w*|memmove|memcpy|memset)\b')

_COMPILED = [(name, re.compile('|'.join(pats))) for name, pats in PHASES]


def classify(stack):
    """Phase of one sample; stack: frame names, leaf first."""
    for name, rx in _COMPILED:
        if any(rx.search(f) for f in stack):
            return name
    if any(f.startswith('[unknown]') for f in stack[:-1]):
        return UNRESOLVED
    return OTHER


def is_allocation(stack):
    return bool(stack) and bool(ALLOCATION.match(stack[0]))


def parse_perf_script(text):
    """Samples of `perf script -F ip,sym`: a list of stacks (leaf first);
    a frame line is "<hex address> <symbol>", samples end at a blank line."""
    stacks, cur = [], []
    for line in text.splitlines():
        s = line.strip()
        if not s:
            if cur:
                stacks.append(cur)
            cur = []
            continue
        parts = s.split(None, 1)
        cur.append(parts[1] if len(parts) == 2 else '[unknown]')
    if cur:
        stacks.append(cur)
    return stacks


def breakdown(stacks):
    """{category: samples} over CATEGORIES, and the allocation samples of
    the time loop (start-up and output left out)."""
    counts = dict.fromkeys(CATEGORIES, 0)
    alloc = 0
    for st in stacks:
        c = classify(st)
        counts[c] += 1
        alloc += c != STARTUP and is_allocation(st)
    return counts, alloc
