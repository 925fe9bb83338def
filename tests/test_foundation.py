# -----------------------------------------------------------------------------
# Foundation: scaledMPPICFoam reproduces the stock MPPICFoam, and runs in
# parallel on a real METIS decomposition conserving parcels and solid mass.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import math
import os
import re
import shutil

import pytest

import casefixtures as fc

FIELDS = ['U.air', 'p', 'phi.air', 'alpha.air']
CLOUD_FIELDS = ['U', 'd', 'nParticle', 'UCorrect']


def compare_runs(a, b, time):
    """Largest relative difference of each gas and cloud field at a time."""
    out = {}
    for f in FIELDS:
        out[f] = fc.max_rel_diff(fc.read_internal(os.path.join(a, time, f)),
                                 fc.read_internal(os.path.join(b, time, f)))
    for f in CLOUD_FIELDS:
        lag = os.path.join(time, 'lagrangian', 'kinematicCloud', f)
        out['cloud ' + f] = fc.max_rel_diff(
            fc.read_cloud_field(os.path.join(a, lag)),
            fc.read_cloud_field(os.path.join(b, lag)))
    out['cloud positions'] = fc.max_rel_diff(
        fc.read_positions(os.path.join(a, time, 'lagrangian', 'kinematicCloud',
                                       'positions')),
        fc.read_positions(os.path.join(b, time, 'lagrangian', 'kinematicCloud',
                                       'positions')))
    return out


@pytest.mark.quick
def test_matches_stock_MPPICFoam(tmp_path):
    """Same case, same steps: our solver and /usr/bin/MPPICFoam agree to
    round-off in every gas and cloud field."""
    ours = fc.make_bed(str(tmp_path/'ours'), end_time=0.03,
                       cloud={'subModels/scalingModel': 'none'})
    fc.stock_compatible(ours)               # what the stock solver has
    stock = str(tmp_path/'stock')
    shutil.copytree(ours, stock)
    fc.run(['scaledMPPICFoam'], cwd=ours, log='log.scaledMPPICFoam')
    fc.run(['/usr/bin/MPPICFoam'], cwd=stock, log='log.MPPICFoam')
    t = fc.latest_time(ours)
    assert t == fc.latest_time(stock) and float(t) > 0
    diffs = compare_runs(ours, stock, t)
    worst = max(diffs, key=diffs.get)
    print('largest relative difference after %s s: %s %.3g'
          % (t, worst, diffs[worst]))
    for name, d in sorted(diffs.items()):
        print('    %-18s %.3g' % (name, d))
    # the parcels moved: the comparison is not of two untouched beds
    u = fc.flat(fc.read_cloud_field(os.path.join(
        ours, t, 'lagrangian', 'kinematicCloud', 'U')))
    assert max(abs(x) for x in u) > 1e-4
    assert all(d < 1e-12 for d in diffs.values()), diffs


@pytest.mark.quick
def test_binary_fields_read_as_their_ascii_originals(tmp_path):
    """Our readers (scaledmppic.foamio) read what OpenFOAM writes in
    binary: a run written in ASCII at 17 digits, converted by OpenFOAM's
    foamFormatConvert, reads to the same values, gas and cloud fields."""
    ascii = fc.make_bed(str(tmp_path/'ascii'), end_time=0.002)
    fc.run(['scaledMPPICFoam'], cwd=ascii, log='log.scaledMPPICFoam')
    binary = str(tmp_path/'binary')
    shutil.copytree(ascii, binary)
    fc.foam_set(binary, 'system/controlDict', 'writeFormat', 'binary')
    fc.run(['foamFormatConvert'], cwd=binary, log='log.foamFormatConvert')
    t = fc.latest_time(ascii)
    cloud = os.path.join('lagrangian', 'kinematicCloud')
    for name in ('alpha.air', 'U.air', 'p'):
        a, b = (os.path.join(c, t, name) for c in (ascii, binary))
        assert re.search(rb'format\s+binary;', open(b, 'rb').read(2000)), name
        assert fc.read_internal(a) == fc.read_internal(b), name
    for name in ('d', 'U', 'nParticle'):
        a, b = (os.path.join(c, t, cloud, name) for c in (ascii, binary))
        assert re.search(rb'format\s+binary;', open(b, 'rb').read(2000)), name
        assert fc.read_cloud_field(a) == fc.read_cloud_field(b), name
    assert len(fc.read_cloud_field(os.path.join(binary, t, cloud, 'd'))) > 1000


def decomposition_of(case):
    """The cell-to-processor list written by decomposePar -cellDist."""
    return fc.read_internal(os.path.join(case, '0', 'cellDist'))


@pytest.mark.quick
def test_metis_decomposition_is_real(tmp_path):
    """decomposePar with method metis loads our libmetisDecomp, and Debian's
    dummy (the fallback) would have refused."""
    case = fc.make_bed(str(tmp_path/'bed'))
    # cells alone (no parcel-load weights), so that the balance is of cells
    fc.foam_remove(case, 'system/decomposeParDict', 'weightField')
    _, out = fc.run(['decomposePar', '-cellDist'], cwd=case,
                    log='log.decomposePar', env={'LD_DEBUG': 'libs'})
    loaded = re.findall(r'calling init: (\S*libmetisDecomp\.so)', out)
    assert loaded, 'libmetisDecomp was not loaded'
    assert all(p.startswith(os.environ['FOAM_USER_LIBBIN']) for p in loaded), loaded
    assert 'Selecting decompositionMethod metis' in out
    cells = decomposition_of(case)
    n0 = sum(1 for c in cells if c == 0)
    assert abs(n0 - (len(cells) - n0)) <= 0.05*len(cells)
    # Without the user library folder the dummy is found, and it fails
    rc, out = fc.run(['decomposePar', '-force'], cwd=case, check=False,
                     env={'LD_LIBRARY_PATH': ''})
    assert rc != 0 and 'dummy' in out


@pytest.mark.quick
def test_load_height_spreads_the_parcel_weights(tmp_path):
    """packedBed's cell weights for decomposePar: by default 1 + parcelCost
    per parcel in its cell (the packed bed, 0.2 m of a 0.4 m mesh); with
    loadHeight the same work spread evenly over the cells whose centres
    lie below it (the expanded bed), 1 above; a loadHeight below the
    static bed is refused, naming the keyword and the allowed range."""
    case = fc.make_bed(str(tmp_path/'bed'))         # 14 x 40 cells of 1 cm
    n = len(fc.read_positions(os.path.join(
        case, 'constant', 'kinematicCloudPositions')))
    cost = 0.5
    fc.foam_set(case, 'system/packedBedDict', 'parcelCost', cost)
    fc.run(['packedBed'], cwd=case, log='log.packedBed.cells')
    packed = fc.read_internal(os.path.join(case, '0', 'parcelLoad'))
    assert len(packed) == 14*40
    assert abs(sum(packed) - (len(packed) + cost*n)) < 1e-9*n
    # only the 20 rows of the packed bed carry parcels
    assert sum(1 for w in packed if w > 1) <= 14*20
    fc.foam_set(case, 'system/packedBedDict', 'loadHeight', 0.3)
    fc.run(['packedBed'], cwd=case, log='log.packedBed.spread')
    spread = fc.read_internal(os.path.join(case, '0', 'parcelLoad'))
    # rows 0-29 (centres 0.005-0.295 m) share the work; rows 30-39 hold none
    loaded = [w for w in spread if w > 1]
    assert len(loaded) == 14*30
    assert all(abs(w - (1 + cost*n/(14*30))) < 1e-9 for w in loaded)
    assert sum(1 for w in spread if w == 1) == 14*10
    fc.foam_set(case, 'system/packedBedDict', 'loadHeight', 0.1)
    rc, out = fc.run(['packedBed'], cwd=case, check=False,
                     log='log.packedBed.bad')
    assert rc != 0
    for words in ('loadHeight 0.1', 'must lie in [0.2', 'static bed',
                  'packedBedDict'):
        assert words in out, words


@pytest.mark.quick
def test_parallel_balance_of_an_expanded_bed(tmp_path):
    """validation/parallelBalance on a bed packed to 0.2 m whose snapshot
    holds its solids evenly up to 0.3 m (rows 0-29 of 40): with the packed
    bed's weights METIS splits the packed rows and one rank holds well over
    half of the expanded bed; with loadHeight 0.3 each holds about half."""
    case = fc.make_bed(str(tmp_path/'bed'))         # 14 x 40 cells of 1 cm
    os.makedirs(os.path.join(case, '0.5'))
    values = '\n'.join('0.5' if i // 14 < 30 else '0' for i in range(14*40))
    with open(os.path.join(case, '0.5', 'kinematicCloud:alphas'), 'w') as f:
        f.write('FoamFile { version 2.0; format ascii; class volScalarField;'
                ' object kinematicCloud:alphas; }\ndimensions [0 0 0 0 0 0 0];'
                '\ninternalField nonuniform List<scalar> %d\n(\n%s\n);\n'
                'boundaryField {}\n' % (14*40, values))
    _, out = fc.run([os.path.join(fc.ROOT, 'validation', 'parallelBalance'),
                     '-case', case, '-loadHeight', '0.3'], cwd=str(tmp_path))
    print(out)
    shares = {m.group(1): float(m.group(2)) for m in re.finditer(
        r'^(packed bed|loadHeight 0.3 m)\s+(\S+)', out, re.M)}
    assert 'the parcels by 1 snapshot of' in out
    assert shares['packed bed'] > 0.6
    assert abs(shares['loadHeight 0.3 m'] - 0.5) < 0.05
    # the case itself is untouched: no decomposition, no new weights
    assert not os.path.exists(os.path.join(case, 'processor0'))
    # a loadHeight below the static bed: packedBed's error, no traceback
    rc, out = fc.run([os.path.join(fc.ROOT, 'validation', 'parallelBalance'),
                      '-case', case, '-loadHeight', '0.1'], cwd=str(tmp_path),
                     check=False)
    assert rc == 2 and 'Traceback' not in out, out
    assert 'packedBed failed with loadHeight 0.1' in out


def test_parallel_metis_conserves_parcels_and_mass(tmp_path):
    """decomposePar (metis), mpirun -np 2 -parallel, reconstructPar: the
    parcels and the solid mass are those of the initial bed."""
    case = fc.make_bed(str(tmp_path/'bed'), end_time=0.03)
    positions = fc.read_cloud_field(os.path.join(
        case, 'constant', 'kinematicCloudPositions'))
    n0 = len(positions)
    mass0 = n0*2000*2500*math.pi/6*0.00019**3
    fc.run_solver(case, ranks=2)
    t = fc.latest_time(case)
    assert abs(float(t) - 0.03) < 1e-9
    n, mass = fc.cloud_mass(os.path.join(case, t))
    print('parcels %d -> %d, solid mass %.12g -> %.12g kg' % (n0, n, mass0, mass))
    assert n == n0
    assert abs(mass - mass0) <= 1e-12*mass0
    # both ranks carried parcels
    for proc in ('processor0', 'processor1'):
        k, _ = fc.cloud_mass(os.path.join(case, proc, t))
        assert 0 < k < n


def test_a_parallel_run_stopped_before_reconstruction_goes_on(tmp_path):
    """foamcase.continue_to (the studies' continuation) on a decomposed
    case whose run ended before reconstructPar, its times on the processors
    only: has_run sees that run, the solver goes on on both ranks from the
    processors' latest time (not from 0), and the new times are
    reconstructed."""
    # binary: an ascii make_bed writes caseSettings into the controlDict,
    # where continue_to's end time would not reach
    case = fc.make_bed(str(tmp_path/'bed'), end_time=0.02, write_interval=0.01,
                       ascii=False)
    fc.run(['decomposePar'], cwd=case, log='log.decomposePar')
    fc.run(['mpirun', '-np', '2', 'scaledMPPICFoam', '-parallel'], cwd=case,
           log='log.scaledMPPICFoam')
    assert not [t for t in fc.time_dirs(case) if float(t) > 0]
    assert fc.decomposed_ranks(case) == 2 and fc.has_run(case)
    rc, log = fc.continue_to(case, 0.04)
    assert rc == 0
    assert abs(float(fc.latest_time(case)) - 0.04) < 1e-9
    text = open(os.path.join(case, log)).read()
    steps = [float(t) for t in re.findall(r'^Time = (\S+)', text, re.M)]
    assert 'nProcs : 2' in text
    assert abs(steps[0] - 0.0202) < 1e-9 and abs(steps[-1] - 0.04) < 1e-9
    # the processors' times reconstructed, the earlier ones among them
    assert [round(float(t), 6) for t in fc.time_dirs(case)] == \
        [0, 0.01, 0.02, 0.03, 0.04]
    assert os.path.isdir(os.path.join(case, fc.latest_time(case), 'lagrangian'))


@pytest.mark.quick
def test_cached_tracking_geometry_is_bit_identical(tmp_path):
    """trackingGeometry cached (the default) against recomputed (OpenFOAM's
    rebuild from the mesh at every call): every gas and cloud field is the
    same to the last bit after 0.05 s, in a bed whose parcels crossed cells
    and tets; and the cached run says so in its log."""
    cached = fc.make_bed(str(tmp_path/'cached'), end_time=0.05,
                         cloud={'subModels/scalingModel': 'similarity'})
    recomputed = str(tmp_path/'recomputed')
    shutil.copytree(cached, recomputed)
    fc.foam_set(recomputed, 'constant/cloudProperties',
                'solution/trackingGeometry', 'recomputed')
    _, out_c = fc.run(['scaledMPPICFoam'], cwd=cached, log='log.cached')
    _, out_r = fc.run(['scaledMPPICFoam'], cwd=recomputed,
                      log='log.recomputed')
    assert re.search(r'Tracking geometry: cached, \d+ tets', out_c)
    assert 'Tracking geometry: recomputed' in out_r
    t = fc.latest_time(cached)
    assert t == fc.latest_time(recomputed) and float(t) > 0
    diffs = compare_runs(cached, recomputed, t)
    print(diffs)
    assert all(d == 0 for d in diffs.values()), diffs
    # the parcels moved, many by more than the tets' size (cells of 1 cm)
    lag = os.path.join(t, 'lagrangian', 'kinematicCloud')
    p0 = fc.read_positions(os.path.join(
        cached, 'constant', 'kinematicCloudPositions'))
    p1 = fc.read_positions(os.path.join(cached, lag, 'positions'))
    moved = sum(1 for a, b in zip(p0, p1)
                if math.dist(a[:3], b[:3]) > 1e-3)
    print('parcels moved by more than 1 mm:', moved, 'of', len(p1))
    assert moved > 100


@pytest.mark.quick
def test_unknown_tracking_geometry_is_refused(tmp_path):
    """A misspelt trackingGeometry stops the run before the first step with
    an error naming the keyword, the file and the allowed values."""
    case = fc.make_bed(str(tmp_path/'bad'), end_time=0.002)
    fc.foam_set(case, 'constant/cloudProperties',
                'solution/trackingGeometry', 'cache')
    rc, out = fc.run(['scaledMPPICFoam'], cwd=case, check=False, timeout=120)
    err = out[out.find('FOAM FATAL'):]
    print(err[:700])
    assert rc != 0 and 'FOAM FATAL IO ERROR' in err
    assert re.search(r'trackingGeometry cache \(solution dictionary of '
                     r'\S*CloudProperties\)', err)
    assert 'allowed: cached' in err and 'recomputed' in err
    assert not os.path.exists(os.path.join(case, '0.0002'))
