# -----------------------------------------------------------------------------
# The tutorials run from their Allrun and produce their profiles and
# pictures; a 2-rank METIS run agrees with the serial one; bed 1 quick
# bubbles (validation/bubblingCheck). Shortened runs on the quick variants'
# grids: 0.4 s and 0.1 s instead of 10 s and 5 s, 3 s for the bubbling.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys

import numpy as np
import pytest

import casefixtures as fc
from scaledmppic import runmeasures as rm


def allrun(tmp_path, bed, *args, name='case', settings=None, seed=None,
           timeout=900):
    """The tutorial copied, its system/caseSettings edited ({entry: value})
    and its packed bed's seed set (if given), and its Allrun run with
    args."""
    case = str(tmp_path/name)
    shutil.copytree(os.path.join(fc.TUTORIALS, bed), case)
    for entry, value in (settings or {}).items():
        fc.foam_set(case, 'system/caseSettings', entry, value)
    if seed is not None:
        fc.foam_set(case, 'system/packedBedDict', 'seed', seed)
    fc.run(['./Allrun'] + list(args), cwd=case, log='log.Allrun',
           timeout=timeout)
    return case


def read_csv(path):
    with open(path) as f:
        r = csv.reader(f)
        head = next(r)
        return head, [list(map(float, row)) for row in r]


@pytest.mark.parametrize('bed,end,static,alpha0', [
    ('bubblingBed1', 0.4, 0.5, 0.55),
    ('bubblingBed2', 0.1, 1.2, 0.56),
])
def test_tutorial_allrun_quick(tmp_path, bed, end, static, alpha0):
    case = allrun(tmp_path, bed, '-quick', '-endTime', str(end))
    out = open(os.path.join(case, 'log.Allrun')).read()
    print(out)
    assert 'Progress: t = %g / %g s (100%%)' % (end, end) in out
    log = open(os.path.join(case, 'log.scaledMPPICFoam')).read()
    assert 'Selecting scalingModel similarity' in log
    assert 'EMMSBubbling drag: Wen-Yu voidage exponent 2.7' in log
    t = fc.latest_time(case)
    assert abs(float(t) - end) < 1e-9    # the end time was written
    n0 = len(fc.read_cloud_field(os.path.join(
        case, 'constant', 'kinematicCloudPositions')))
    n, _ = fc.cloud_mass(os.path.join(case, t))
    print('%s: %d parcels at the start, %d at %s s' % (bed, n0, n, t))
    assert n == n0                       # no parcel lost
    for f in ('axial.csv', 'lateral.csv', 'profiles.png', 'snapshots.png'):
        assert os.path.getsize(os.path.join(case, 'profiles', f)) > 100, f
    head, axial = read_csv(os.path.join(case, 'profiles', 'axial.csv'))
    assert head == ['z_m', 'eps_s']
    # a bed: dense at the bottom, empty at the top, solids where they were
    dz = axial[1][0] - axial[0][0]
    assert axial[0][1] > 0.4 and axial[-1][1] < 0.01
    solids = sum(e for _, e in axial)*dz
    print('solids height %.4f m, static bed %.4f m' % (solids, static*alpha0))
    assert abs(solids - static*alpha0) < 0.1*static*alpha0
    head, lateral = read_csv(os.path.join(case, 'profiles', 'lateral.csv'))
    assert head == ['x_m', 'eps_s', 'v_p_m_per_s'] and len(lateral) > 10


def test_allrun_time_step_option(tmp_path):
    # -deltaT replaces the variant's time step; a bad one is refused
    case = allrun(tmp_path, 'bubblingBed1', '-deltaT', '5e-4', '-endTime',
                  '0.002', '-noPlots')
    out = open(os.path.join(case, 'log.Allrun')).read()
    assert 'in steps of 0.0005 s' in out
    log = open(os.path.join(case, 'log.scaledMPPICFoam')).read()
    assert log.split('\nTime = ')[-1].startswith('0.002\n')
    assert log.count('\nTime = ') == 4          # 0.002 s in steps of 5e-4
    for bad in ('0', 'abc'):
        rc, text = fc.run(['./Allrun', '-deltaT', bad], cwd=case, check=False)
        assert rc != 0 and '-deltaT needs a time step in s' in text, text


def test_a_variant_brings_its_own_n_p_and_np_overrides_it(tmp_path):
    """The variant's nParticle (the full one's: the paper's largest n_p) is
    what Allrun runs without -np; -np wins over it."""
    for name, args, n_p in (('own', [], 500), ('option', ['-np', '700'], 700)):
        case = allrun(tmp_path, 'bubblingBed1', '-endTime', '0.002',
                      '-noPlots', *args, name=name,
                      settings={'quick/nParticle': 500})
        out = open(os.path.join(case, 'log.Allrun')).read()
        assert 'n_p %d, scalingModel' % n_p in out, out
        log = open(os.path.join(case, 'log.scaledMPPICFoam')).read()
        assert re.search(r'n_p\s+= %d \.\. %d' % (n_p, n_p), log), name


def test_parallel_agrees_with_serial(tmp_path):
    """2 METIS ranks against 1 on bed 1 (quick grid, 0.4 s, averages over
    the last 0.2 s): the same parcels and mass, and a time-averaged axial
    profile no further from the serial one than the serial run's from a
    serial run of another initial bed (packedBed seed 2): the runs are not
    bitwise equal (the ranks sum the dual averages and the linear solvers
    in another order, and parcel noise grows any round-off difference), so
    the tolerance is the spread that the bed's own chaos gives, measured in
    the test, twice over (one draw of each: a ratio of 1 is the expected
    value, not a bound). Measured: 2 ranks rms 0.0051, largest 0.0254;
    another initial bed rms 0.0061, largest 0.0237 (ratios 0.84 and 1.07;
    the earlier fixed bounds, 0.02 and 0.15, were 4 and 6 times the
    difference)."""
    serial = allrun(tmp_path, 'bubblingBed1', '-endTime', '0.4', '-noPlots',
                    name='serial')
    par = allrun(tmp_path, 'bubblingBed1', '-endTime', '0.4', '-noPlots',
                 '-ranks', '2', name='parallel')
    other = allrun(tmp_path, 'bubblingBed1', '-endTime', '0.4', '-noPlots',
                   name='seed2', seed=2)
    for case in (serial, par, other):
        fc.run(['bedProfiles'], cwd=case)
    t = fc.latest_time(serial)
    assert fc.latest_time(par) == t
    n1, m1 = fc.cloud_mass(os.path.join(serial, t))
    n2, m2 = fc.cloud_mass(os.path.join(par, t))
    assert n1 == n2 and abs(m1 - m2) <= 1e-12*m1

    def differences(a, b):
        _, pa = read_csv(os.path.join(a, 'profiles', 'axial.csv'))
        _, pb = read_csv(os.path.join(b, 'profiles', 'axial.csv'))
        d = [x[1] - y[1] for x, y in zip(pa, pb)]
        return (math.sqrt(sum(x*x for x in d)/len(d)),
                max(abs(x) for x in d))
    rms, diff = differences(serial, par)
    rms_seed, diff_seed = differences(serial, other)
    print('axial eps_s profile against the serial run: 2 ranks rms %.4f, '
          'largest %.4f; another initial bed rms %.4f, largest %.4f'
          % (rms, diff, rms_seed, diff_seed))
    assert rms_seed > 0                     # the seed changed the bed
    assert rms <= 2*rms_seed and diff <= 2*diff_seed


def test_bed1_quick_bubbles(tmp_path):
    """Bed 1 quick at its default n_p, shortened to 3 s with eps_s snapshots
    every 0.05 s, checked from 1 s by validation/bubblingCheck: a tracked
    bubble (a void region holding 3 x 3 cells, paired between snapshots)
    rising by a cell or more over two pairs in a row in at least a quarter
    of the snapshot pairs (the check's negative controls are in
    tests/unit/test_bubbles.py); the bed expanded above its static height
    and well below the top; every parcel still in the domain; and the gas
    carrying the bed (the mean inlet pressure within 15% of the bed's
    weight per area; the drag, bedMonitor's dragSupport, within 10%, and
    the inlet pressure within 0.06 of the weight of the drag)."""
    case = allrun(tmp_path, 'bubblingBed1', '-quick', '-endTime', '3',
                  '-noPlots', name='bed1',
                  settings={'quick/writeInterval': 0.05}, timeout=1200)
    report = os.path.join(case, 'bubbling.json')
    rc, out = fc.run([sys.executable,
                      os.path.join(fc.ROOT, 'validation', 'bubblingCheck'),
                      '-case', case, '-from', '1', '-json', report],
                     cwd=case, check=False)
    print(out)
    res = json.load(open(report))
    assert res['snapshots'] >= 40
    assert res['pairs_with_rising_bubble'] >= 0.25*res['snapshot_pairs']
    assert res['rise_velocity_median'] > 0.02          # m/s: it moves
    assert res['static_bed_m'] < res['mean_bed_height_m'] < 0.9
    assert rc == 0 and res['bubbling']
    n0 = len(fc.read_cloud_field(os.path.join(
        case, 'constant', 'kinematicCloudPositions')))
    n, _ = fc.cloud_mass(os.path.join(case, fc.latest_time(case)))
    assert n == n0
    assert abs(res['mean_inlet_pressure_Pa']/res['bed_weight_Pa'] - 1) < 0.15
    # bedMonitor's dragSupport: the drag carries the bed (it is fluidized),
    # and the gas's pressure drop carries what the drag gives the gas (at
    # phi_1 0.07; measured here 1.027 and 0.985; the sweep's 12 s runs at
    # n_p 250 and 1000: 0.02-0.04 apart)
    t, w, drag = rm.table_window(case, 'bedMonitor', 'dragSupport', 1, 3)
    support = float(np.sum(w*drag)/np.sum(w))
    pressure = res['mean_inlet_pressure_Pa']/res['bed_weight_Pa']
    print('drag on the parcels / weight %.3f, inlet pressure / weight %.3f'
          % (support, pressure))
    assert len(t) > 1000 and abs(support - 1) < 0.1
    assert abs(pressure - support) < 0.06


@pytest.mark.quick
@pytest.mark.parametrize('bed', ['bubblingBed1', 'bubblingBed2',
                                 'referenceBed', 'referenceBedWide'])
def test_allrun_works_from_sh_without_the_environment(bed):
    """A tutorial's ./Allrun (a /bin/sh script) run by sh with no OpenFOAM
    environment sourced reruns itself under bash and sources ours: -help
    prints its options (it failed with "Bad substitution")."""
    env = {'PATH': '/usr/bin:/bin', 'HOME': os.environ.get('HOME', '/root')}
    p = subprocess.run(['sh', os.path.join(fc.TUTORIALS, bed, 'Allrun'),
                        '-help'], env=env, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, universal_newlines=True,
                       timeout=120)
    print(p.stdout[:800])
    assert p.returncode == 0, p.stdout
    assert 'Bad substitution' not in p.stdout
    assert '-np N' in p.stdout and '-endTime T' in p.stdout
    # every option of the usage lines has its own entry, saying its default
    usage, _, body = p.stdout.partition('\n\n')
    entries = re.split(r'\n\s+(?=-\w)', '\n' + body)
    texts = {e.split()[0]: e for e in entries if e.strip().startswith('-')}
    for option in set(re.findall(r'\[(-\w+)', usage)) - {'-full'}:
        assert option in texts, option
        assert 'default' in texts[option], texts[option]


def cell_centres(case):
    return np.array(sorted(map(tuple, np.round(
        fc.read_internal(os.path.join(case, '0', 'C')), 12))))


def patch_sizes(case):
    text = open(os.path.join(case, 'constant', 'polyMesh', 'boundary')).read()
    return dict(re.findall(r'(\w+)\s*\{[^}]*?nFaces\s+(\d+);', text))


@pytest.mark.quick
def test_alternating_columns_are_the_same_cells_and_patches(tmp_path):
    """meshBlocks alternatingColumns: Allrun writes one block per column
    for the variant's grid (here 8 x 20) and meshes it; the cells and the
    patches are the single block's, and the bed runs. A meshBlocks that is
    neither is refused, naming the entry and what is allowed."""
    grid = {'quick/nx': 8, 'quick/ny': 20}
    single = allrun(tmp_path, 'bubblingBed1', '-endTime', '0.003',
                    '-noPlots', name='single', settings=grid)
    turned = allrun(tmp_path, 'bubblingBed1', '-endTime', '0.003',
                    '-noPlots', name='turned',
                    settings=dict(grid, meshBlocks='alternatingColumns'))
    log = open(os.path.join(turned, 'log.Allrun')).read()
    assert '8 x 20 cells (alternatingColumns mesh blocks)' in log
    blocks = open(os.path.join(turned, 'system',
                               'blockMeshDict.alternatingColumns')).read()
    assert len(re.findall(r'hex \(', blocks)) == 8
    assert patch_sizes(turned) == patch_sizes(single) == {
        'inlet': '8', 'outlet': '8', 'walls': '40', 'frontAndBack': '320'}
    a, b = cell_centres(single), cell_centres(turned)
    assert a.shape == (160, 3) and np.abs(a - b).max() < 1e-12
    # the order differs: a block a column numbers the cells column by column
    assert not np.allclose(fc.read_internal(os.path.join(single, '0', 'C')),
                           fc.read_internal(os.path.join(turned, '0', 'C')))
    assert abs(float(fc.latest_time(turned)) - 0.003) < 1e-9
    bad = str(tmp_path/'bad')
    shutil.copytree(os.path.join(fc.TUTORIALS, 'bubblingBed1'), bad)
    fc.foam_set(bad, 'system/caseSettings', 'meshBlocks', 'checkerboard')
    p = subprocess.run(['./Allrun', '-endTime', '0.003'], cwd=bad,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, timeout=120)
    assert p.returncode != 0
    assert ('system/caseSettings: meshBlocks checkerboard: allowed single '
            '(system/blockMeshDict) or alternatingColumns') in p.stdout
    assert not os.path.exists(os.path.join(bad, 'constant', 'polyMesh'))
