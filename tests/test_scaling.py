# -----------------------------------------------------------------------------
# Scaling models (none, similarity, power) with explicit and implicit packing.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import math
import os
import re
import shutil

import pytest

import casefixtures as fc
from test_foundation import compare_runs
from columns import static_column

CLOUD = 'constant/cloudProperties'


def run_solver(case, solver='scaledMPPICFoam', timeout=600):
    fc.run([solver], cwd=case, log='log.' + os.path.basename(solver),
           timeout=timeout)
    return fc.latest_time(case)


@pytest.mark.quick
def test_similarity_with_one_particle_per_parcel_equals_none(tmp_path):
    """n_p = 1 means k = 1: similarity must give the classic results."""
    # n_p = 1 needs few particles: a shallow bed of 1 mm particles
    kw = dict(n_particle=1, d=0.001, bed_height=0.03, end_time=0.02)
    none = fc.make_bed(str(tmp_path/'none'),
                       cloud={'subModels/scalingModel': 'none'}, **kw)
    sim = fc.make_bed(str(tmp_path/'similarity'),
                      cloud={'subModels/scalingModel': 'similarity'}, **kw)
    t = run_solver(none)
    assert run_solver(sim) == t
    diffs = compare_runs(none, sim, t)
    print('largest relative difference: %.3g' % max(diffs.values()))
    assert max(diffs.values()) == 0, diffs


def test_implicit_packing_none_matches_stock(tmp_path):
    """Our implicit packing with scalingModel none is OpenFOAM's."""
    ours = fc.make_bed(str(tmp_path/'ours'), end_time=0.03,
                       cloud={'subModels/scalingModel': 'none',
                              'subModels/packingModel': 'implicit'})
    fc.stock_compatible(ours)               # what the stock solver has
    stock = str(tmp_path/'stock')
    shutil.copytree(ours, stock)
    t = run_solver(ours)
    assert run_solver(stock, '/usr/bin/MPPICFoam') == t
    diffs = compare_runs(ours, stock, t)
    print('largest relative difference: %.3g' % max(diffs.values()))
    assert max(diffs.values()) < 1e-12, diffs


@pytest.mark.parametrize('model', ['none', 'similarity'])
def test_implicit_packing_conserves_mass(tmp_path, model):
    case = fc.make_bed(str(tmp_path/model), end_time=0.04,
                       cloud={'subModels/scalingModel': model,
                              'subModels/packingModel': 'implicit'})
    n0 = len(fc.read_cloud_field(os.path.join(
        case, 'constant', 'kinematicCloudPositions')))
    mass0 = n0*2000*2500*math.pi/6*0.00019**3
    t = run_solver(case)
    n, mass = fc.cloud_mass(os.path.join(case, t))
    log = open(os.path.join(case, 'log.scaledMPPICFoam')).read()
    assert 'Selecting scalingModel ' + model in log
    print('%s: parcels %d -> %d, mass %.12g -> %.12g' % (model, n0, n, mass0, mass))
    assert n == n0 and abs(mass - mass0) <= 1e-12*mass0


def set_cloud_nparticle(lag_file, values):
    """Give the parcels of an ASCII nParticle file the values in turn."""
    text = open(lag_file).read()
    head = text[:re.search(r'FoamFile\s*\{[^}]*\}', text).end()]
    n = len(fc.read_cloud_field(lag_file))
    body = '\n%d\n(\n%s\n)\n' % (n, '\n'.join(
        repr(float(values[i % len(values)])) for i in range(n)))
    open(lag_file, 'w').write(head + body)
    return n


def read_corrections(path):
    """{(origProc, origId): (n_p, dU, below)}: below is true where the
    averaging stays below the parcel's continuation point (stressGradient;
    always true for explicit), so that the correction is 1/k^m of tau's."""
    rows = {}
    for line in open(path):
        f = line.split()
        below = len(f) < 8 or float(f[7]) < float(f[6])
        rows[(int(f[0]), int(f[1]))] = (float(f[2]), tuple(map(float, f[3:6])),
                                        below)
    return rows


# twenty distinct n_p: more than stressGradient keeps exactly (16), so that
# its factors share logarithmic bins
TWENTY = [round(500*8**(i/19.0)) for i in range(20)]


@pytest.mark.parametrize('packing,nps', [
    ('explicit', [500, 2000, 4000]),
    ('stressGradient', [500, 2000, 4000]),
    ('stressGradient', TWENTY)], ids=['explicit', 'stressGradient',
                                      'stressGradient-binned'])
@pytest.mark.quick
def test_packing_correction_is_one_over_k_per_parcel(tmp_path, packing, nps):
    """Each parcel's packing correction (explicit: before limiting) under
    similarity is 1/k of that under none, k from its own n_p, and under
    power with m = 0.5 it is n_p^(-1/6) of it (computed here, not by the
    code under test). stressGradient continues the stress above a
    continuation point that depends on k and the step (0.597 for k = 1 at
    2e-4 s on 10 mm cells), so its 1/k is exact where the nodes a parcel's
    correction comes from lie below that point in all three runs: those
    parcels are compared (the tool writes both figures). With twenty
    distinct n_p the factors share 16 bins (the log says so), the 1/k stays
    exact, and the parcels of one bin share its continuation point."""
    case = fc.make_bed(str(tmp_path/'bed'), end_time=0.02, alpha_s=0.45,
                       cloud={'subModels/scalingModel': 'none',
                              'subModels/packingModel': packing})
    t = run_solver(case)
    # parcels of three n_p in one cloud
    set_cloud_nparticle(os.path.join(case, t, 'lagrangian', 'kinematicCloud',
                                     'nParticle'), nps)
    out = {}
    fc.foam_set(case, CLOUD, 'subModels/powerCoeffs/exponent', 0.5)
    for model in ('none', 'similarity', 'power'):
        fc.foam_set(case, CLOUD, 'subModels/scalingModel', model)
        fc.run(['Test-scaledPackingCorrection', '-latestTime'], cwd=case,
               log='log.test.' + model)
        out[model] = read_corrections(os.path.join(
            case, 'postProcessing', 'packingCorrection', t, model + '.dat'))
    none, sim, power = out['none'], out['similarity'], out['power']
    assert none.keys() == sim.keys() == power.keys()
    corrected = [i for i in none if any(none[i][1])
                 and all(o[i][2] for o in out.values())]
    seen = sorted(set(none[i][0] for i in corrected))
    print('%d parcels, %d corrected, n_p of corrected parcels %s'
          % (len(none), len(corrected), seen))
    assert len(corrected) > 50 and seen == sorted(float(x) for x in nps)
    if len(nps) > 16:
        log = open(os.path.join(case, 'log.test.similarity')).read()
        stars = set(float(line.split()[6]) for line in open(os.path.join(
            case, 'postProcessing', 'packingCorrection', t,
            'similarity.dat')))
        print('continuation points of the similarity parcels: %d distinct'
              % len(stars))
        assert "(bin's largest)" in log
        assert 1 < len(stars) <= 16
    worst = worst_power = 0.0
    for i in corrected:
        npi, dn, _ = none[i]
        ds, dp = sim[i][1], power[i][1]
        k = npi**(1.0/3)
        f = npi**(-0.5/3.0)
        scale = max(abs(x) for x in dn) or 1.0
        worst = max(worst, max(abs(a/k - b) for a, b in zip(dn, ds))/scale)
        worst_power = max(worst_power,
                          max(abs(a*f - b) for a, b in zip(dn, dp))/scale)
    print('largest |dU_none/k - dU_similarity| / |dU_none| = %.3g, '
          '|dU_none n_p^(-1/6) - dU_power(0.5)| / |dU_none| = %.3g'
          % (worst, worst_power))
    assert worst < 1e-12 and worst_power < 1e-12
    # and the two scaled runs differ (the exponent reached the code)
    assert any(power[i][1] != sim[i][1] for i in corrected)


# --------------------------------------------------------- physical check
PSOLID, BETA, ALPHA_PACKED = 2000.0, 2.0, 0.6


def equilibrium_profile(solid_height, k_m, dz=1e-5):
    """A column at rest: d(p_s/k^m)/dz = -(rho_p - rho_g) g eps_s, with
    p_s = pSolid eps^beta/(alphaPacked - eps) (Eq. 26); [(depth below the
    surface, eps_s)], bottom last."""
    return static_column(
        solid_height,
        lambda e: PSOLID*e**BETA/(ALPHA_PACKED - e)/k_m, ALPHA_PACKED, dz)


def column_profile(case, t, width, depth, nbins):
    """eps_s against height from the parcels: volume in horizontal bins."""
    lag = os.path.join(case, t, 'lagrangian', 'kinematicCloud')
    pos = fc.read_positions(os.path.join(lag, 'positions'))
    npc = fc.read_cloud_field(os.path.join(lag, 'nParticle'))
    d = fc.read_cloud_field(os.path.join(lag, 'd'))
    # the bed's top: 99.5% of the parcels below (a stray parcel is no bed)
    ys = sorted(p[1] for p in pos)
    top = ys[int(0.995*(len(ys) - 1))]
    h = top/nbins
    vol = [0.0]*nbins
    for p, n, x in zip(pos, npc, d):
        if p[1] < top:
            vol[int(p[1]/h)] += n*math.pi/6*x**3
    return [((i + 0.5)*h, v/(h*width*depth)) for i, v in enumerate(vol)], top


def test_packed_column_settles_denser_under_similarity(tmp_path):
    """A column at eps_s 0.2 compacts under gravity onto a closed bottom.
    At rest the solid stress carries the weight; with 1/k of the stress the
    scaled method must pack measurably denser at the bottom, by what the
    equilibrium of Eq. 26 predicts. The column starts looser than both
    predicted bottom packings but already touching, so that it compacts
    slowly: the explicit model stops compaction and never expands a bed, so
    a column that falls onto the bottom stays as dense as the impact made
    it."""
    width, depth, n_p = 0.02, 0.002, 200
    k = n_p**(1.0/3)
    bed0, alpha0 = 0.15, 0.2
    results = {}
    for model, k_m in (('none', 1.0), ('similarity', k)):
        case = fc.make_bed(
            str(tmp_path/model), nx=4, ny=80, height=0.4,
            bed_height=bed0, alpha_s=alpha0, n_particle=n_p,
            end_time=1.0, delta_t=2.5e-4, write_interval=1.0,
            settings={'width': width, 'inletVelocity': 0},
            cloud={'subModels/scalingModel': model,
                   'subModels/packingModel': 'explicit',
                   'subModels/explicitCoeffs/particleStressModel/pSolid': PSOLID})
        t = run_solver(case)
        prof, top = column_profile(case, t, width, depth, 30)
        # the lowest fifth of the bed, above the bottom's first bin
        n5 = max(2, len(prof)//5)
        measured = sum(e for _, e in prof[1:n5 + 1])/n5
        pred = equilibrium_profile(alpha0*bed0, k_m)
        zbed = pred[-1][0]
        # the predicted eps over the same heights above the bottom
        lo, hi = prof[1][0] - 0.5*top/30, prof[n5][0] + 0.5*top/30
        sel = [e for z, e in pred if lo <= zbed - z <= hi]
        predicted = sum(sel)/len(sel)
        results[model] = (measured, predicted, top, zbed)
        print('%-10s bottom eps_s measured %.3f predicted %.3f; bed height '
              'measured %.3f m predicted %.3f m'
              % (model, measured, predicted, top, zbed))
    (m0, p0, h0, z0), (m1, p1, h1, z1) = results['none'], results['similarity']
    print('difference similarity - none: measured %.3f predicted %.3f'
          % (m1 - m0, p1 - p0))
    assert p1 > p0 + 0.1                 # the prediction separates them
    assert m1 > m0 + 0.05                # measurably denser under similarity
    assert h1 < h0                       # and a shorter column
    # The static balance is where the stress alone would hold the column:
    # the explicit model, which acts only on motion relative to the local
    # mean, compacts at least that far (measured here: the classic column
    # further, by 0.12; the scaled one to within 0.04 of it).
    for m, p in ((m0, p0), (m1, p1)):
        assert m > 0.9*p
    assert abs(m1 - p1) < 0.15*p1


def test_stress_gradient_column_rests_at_the_equilibrium(tmp_path):
    """The stressGradient packing model puts -grad(tau)/(k^m rho_p alpha)
    on every parcel, so a column at rest must sit at the static balance of
    Eq. 26 with 1/k^m (Eq. 43) - not only beyond it, as the explicit model
    does. The same column as above, settled for 1 s: the bottom packing of
    both models within 7% of its prediction (the predictions differ by
    more than 0.1, so a model that drops or doubles the 1/k fails)."""
    width, depth, n_p = 0.02, 0.002, 200
    k = n_p**(1.0/3)
    bed0, alpha0 = 0.15, 0.2
    for model, k_m in (('none', 1.0), ('similarity', k)):
        case = fc.make_bed(
            str(tmp_path/model), nx=4, ny=80, height=0.4,
            bed_height=bed0, alpha_s=alpha0, n_particle=n_p,
            end_time=1.0, delta_t=2.5e-4, write_interval=1.0,
            settings={'width': width, 'inletVelocity': 0},
            cloud={'subModels/scalingModel': model,
                   'subModels/packingModel': 'stressGradient',
                   'subModels/stressGradientCoeffs/particleStressModel/pSolid':
                   PSOLID})
        t = run_solver(case)
        prof, top = column_profile(case, t, width, depth, 30)
        n5 = max(2, len(prof)//5)
        measured = sum(e for _, e in prof[1:n5 + 1])/n5
        pred = equilibrium_profile(alpha0*bed0, k_m)
        zbed = pred[-1][0]
        lo, hi = prof[1][0] - 0.5*top/30, prof[n5][0] + 0.5*top/30
        sel = [e for z, e in pred if lo <= zbed - z <= hi]
        predicted = sum(sel)/len(sel)
        print('%-10s bottom eps_s measured %.3f predicted %.3f; bed height '
              'measured %.3f m predicted %.3f m'
              % (model, measured, predicted, top, zbed))
        assert abs(measured - predicted) < 0.07*predicted
        assert abs(top - zbed) < 0.1*zbed


# ------------------------------------------------------------- bad input
@pytest.mark.parametrize('edit,expect', [
    ({'subModels/scalingModel': None}, ['scalingModel', 'none', 'power', 'similarity']),
    ({'subModels/scalingModel': 'linear'}, ['linear', 'none', 'power', 'similarity']),
    ({'subModels/scalingModel': 'power', 'subModels/powerCoeffs/exponent': -1},
     ['exponent', 'powerCoeffs', '>= 0']),
    ({'subModels/scalingModel': 'power', 'subModels/powerCoeffs/exponent': 'nan'},
     ['exponent', 'powerCoeffs']),
    ({'subModels/scalingModel': 'power', 'subModels/powerCoeffs': None},
     ['powerCoeffs']),
], ids=['missing', 'unknown', 'negative-exponent', 'nan-exponent',
        'missing-coeffs'])
@pytest.mark.quick
def test_bad_scaling_input_is_a_clear_error(tmp_path, edit, expect):
    case = fc.make_bed(str(tmp_path/'bed'), end_time=0.002)
    for entry, value in edit.items():
        if value is None:
            fc.foam_remove(case, CLOUD, entry)
        else:
            fc.foam_set(case, CLOUD, entry, value)
    rc, out = fc.run(['scaledMPPICFoam'], cwd=case, check=False, timeout=120)
    err = out[out.find('FOAM FATAL'):]
    print(err[:600])
    assert rc != 0
    assert 'FOAM FATAL IO ERROR' in out
    # ours say cloudProperties; OpenFOAM's own name kinematicCloudProperties
    assert re.search(r'[cC]loudProperties', err)
    for word in expect:
        assert word in err, word
    assert 'Segmentation' not in out and 'sigsegv' not in out.lower()


@pytest.mark.quick
def test_the_start_up_report_gives_the_parcels_per_cell(tmp_path):
    """The scaling report's parcels per occupied cell: at the start, the
    packed bed's, at most alpha_s/phi_1 (the emulsion's count; fewer where
    the top row is partly filled); in a bed twice as deep at the same n_p,
    phi_1 halves and the count doubles (the depth study's lever)."""
    figures = []
    for depth in (0.002, 0.004):
        case = fc.make_bed(str(tmp_path/('depth%g' % depth)), end_time=2e-4,
                           settings={'depth': depth})
        _, out = fc.run(['scaledMPPICFoam'], cwd=case,
                        log='log.scaledMPPICFoam')
        phi = float(re.search(r'largest fill of one parcel phi_1 = (\S+)',
                              out).group(1))
        ppc = float(re.search(r'parcels per occupied cell \(mean\) = (\S+)',
                              out).group(1))
        assert 0.8*0.55/phi < ppc <= 1.01*0.55/phi, (phi, ppc)
        figures.append((phi, ppc))
    (phi1, ppc1), (phi2, ppc2) = figures
    assert phi2 == pytest.approx(phi1/2, rel=1e-6)
    assert ppc2 == pytest.approx(2*ppc1, rel=0.08)
