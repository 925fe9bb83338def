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


def parse_perf_script(text, addresses=False):
    """Samples of `perf script -F ip,sym`: a list of stacks (leaf first);
    a frame line is "<hex address> <symbol>", samples end at a blank line.
    With addresses, each frame is (symbol, address): the address of a
    caller's frame tells its call sites apart."""
    stacks, cur = [], []
    for line in text.splitlines():
        s = line.strip()
        if not s:
            if cur:
                stacks.append(cur)
            cur = []
            continue
        parts = s.split(None, 1)
        sym = parts[1] if len(parts) == 2 else '[unknown]'
        cur.append((sym, parts[0]) if addresses else sym)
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


# The parcel loop of a step, split by what its leaf frame does (issue: where
# the tracking's time goes). A sample belongs to the parcel loop when a frame
# is a parcel's move; its part is the first of PARCEL_PARTS whose pattern its
# leaf matches. Inlined code counts as its caller's: the tracking's inlined
# helpers are inside trackToStationaryTri, and with the cached transforms
# the whole tri tracking is inlined into KinematicParcel::move.
PARCEL_LOOP = re.compile(r'KinematicParcel<.*>::move|MPPICParcel<.*>::move')
GEOMETRY = re.compile(
    r'\btetIndices::|polyMesh::(tetBasePtIs|faces|points|faceOwner|'
    r'faceNeighbour|geometricD|cellCentres)\b|primitiveMesh::cellCentres|'
    r'particle::(position|stationaryTet|currentTet|deviationFromMeshCentre)|'
    r'meshTools::constrain|particleTetCache')
IN_TRACK = re.compile(r'particle::trackTo')
PARCEL_PARTS = [
    ('face-hit arithmetic', r'particle::(trackTo\w*|changeTet|changeFace|'
                            r'changeCell|reflect|rotate|hitFace)\b'),
    ('interpolation', r'interpolation\w*<.*>::interpolate|setCellValues|'
                      r'CachedDual<.*>::interpolate'),
    ('forces', r'ParticleForce|DragForce|EMMSBubbling|HdModel|'
               r'KinematicParcel<.*>::calc|integrationScheme|forceSuSp|'
               r'\bpow\b|__ieee754'),
    ('packing and averaging', r'PackingModel|ParticleStress|'
                              r'CorrectionLimiting|AveragingMethod|'
                              r'DampingModel|IsotropyModel'),
    ('loop overhead', r'KinematicParcel<.*>::move|MPPICParcel<.*>::move|'
                      r'Cloud<.*>::move|CloudFunctionObject|'
                      r'TrackingLimit|EscapeAccounting|DLListBase|'
                      r'PatchInteraction|trackingData'),
]
_PARTS = [(n, re.compile(p)) for n, p in PARCEL_PARTS]
TRACK_PARTS = (['tet geometry and transforms (in the tracking)',
                'tet geometry and transforms (position() and other calls)']
               + [n for n, _ in PARCEL_PARTS] + ['other'])


def parcel_part(leaf, stack):
    """Part of a parcel-loop sample; leaf: its leaf symbol; stack: all its
    symbols."""
    if GEOMETRY.search(leaf):
        if any(IN_TRACK.search(f) for f in stack):
            return TRACK_PARTS[0]
        return TRACK_PARTS[1]
    for name, rx in _PARTS:
        if rx.search(leaf):
            return name
    return 'other'


def parcel_loop_split(stacks):
    """Parcel-loop samples by part and by pass. stacks: from
    parse_perf_script(..., addresses=True). A pass is told by the address of
    the MPPICParcel::move frame that called KinematicParcel::move (its two
    call sites: the motion and the packing correction's track); the one with
    more force samples is the motion. Returns ({part: samples},
    {'motion pass' | 'correction pass' | 'no-track passes': samples})."""
    parts = dict.fromkeys(TRACK_PARTS, 0)
    by_site = {}
    forces_at = {}
    no_track = 0
    for st in stacks:
        syms = [f for f, _ in st]
        if not any(PARCEL_LOOP.search(f) for f in syms):
            continue
        part = parcel_part(syms[0], syms)
        parts[part] += 1
        site = None
        for i, (f, addr) in enumerate(st):
            if re.search(r'MPPICParcel<.*>::move', f):
                if i > 0 and re.search(r'KinematicParcel<.*>::move',
                                       st[i - 1][0]):
                    site = addr
                break
        if site is None:
            no_track += 1
            continue
        by_site[site] = by_site.get(site, 0) + 1
        forces_at[site] = forces_at.get(site, 0) + (part == 'forces')
    passes = {'motion pass': 0, 'correction pass': 0,
              'no-track passes': no_track}
    sites = sorted(by_site, key=lambda a: -forces_at[a])
    for k, a in enumerate(sites):
        passes['motion pass' if k == 0 else 'correction pass'] += by_site[a]
    return parts, passes
