# -----------------------------------------------------------------------------
# The readers of what OpenFOAM and our function objects write
# (scaledmppic.foamio): postProcessing tables over restarts, the divergence
# guard's verdict, ASCII fields, and the sweep's notion of a written time.
# Synthetic files in the formats OpenFOAM v1912 writes; no OpenFOAM needed.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import os
import time

import pytest

from scaledmppic import foamio
from scaledmppic.studies import sweep
from scaledmppic.studies.sweep import Run

HEADER = ('# bedMonitor: the progress of the run\n'
          '# Time          \tparcels   \tbedHeight \twallTime  \n')


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, 'w') as f:
        f.write(text)


def rows(times, wall0=0.0):
    return ''.join('%g\t%d\t0.5\t%g\n' % (t, 100 + i, wall0 + i)
                   for i, t in enumerate(times))


def test_a_table_cut_off_in_its_last_row(tmp_path):
    """A run killed while its function object wrote a row: the short last
    row is dropped, the complete rows are read."""
    case = str(tmp_path)
    pp = os.path.join(case, 'postProcessing', 'bedMonitor')
    write(os.path.join(pp, '0', 'bedMonitor.dat'),
          HEADER + rows([0.1, 0.2]) + '0.3\t102\t0.')
    table = foamio.read_dat(case, 'bedMonitor')
    assert table['Time'] == [0.1, 0.2]
    assert table['wallTime'] == [0, 1]


def test_tables_of_a_continued_run(tmp_path):
    """A run to 0.4 s stopped, continued from its write at 0.2 s, and the
    continued part started twice from 0.2 (OpenFOAM then names the second
    file bedMonitor_0.2.dat): three parts; the joined table takes each
    later part from its start time on."""
    case = str(tmp_path)
    pp = os.path.join(case, 'postProcessing', 'bedMonitor')
    write(os.path.join(pp, '0', 'bedMonitor.dat'),
          HEADER + rows([0.1, 0.2, 0.3]))
    write(os.path.join(pp, '0.2', 'bedMonitor.dat'), HEADER + rows([0.3]))
    time.sleep(0.01)
    write(os.path.join(pp, '0.2', 'bedMonitor_0.2.dat'),
          HEADER + rows([0.3, 0.4], wall0=10))
    write(os.path.join(pp, 'notATime', 'x.dat'), HEADER + rows([9]))
    parts = foamio.read_dat_parts(case, 'bedMonitor')
    assert [p['Time'] for p in parts] == [[0.1, 0.2, 0.3], [0.3], [0.3, 0.4]]
    assert list(parts[0]) == ['Time', 'parcels', 'bedHeight', 'wallTime']
    joined = foamio.read_dat(case, 'bedMonitor')
    assert joined['Time'] == [0.1, 0.2, 0.3, 0.4]
    assert joined['wallTime'] == [0, 1, 10, 11]
    assert foamio.read_dat(case, 'nothing') == {}
    # what the solver spent over the three parts: each part's wall time
    # counts once (its last figure), every step of every part counts
    cost = sweep.solver_cost(case)
    assert cost == dict(parcels=100, wall_s=2 + 0 + 11, steps=6,
                        last_time=0.4)
    assert sweep.solver_cost(str(tmp_path/'empty')) == dict(
        parcels=0, wall_s=0.0, steps=0, last_time=0.0)


def test_verdict_of_the_last_part(tmp_path):
    case = str(tmp_path)
    pp = os.path.join(case, 'postProcessing', 'divergenceGuard')
    write(os.path.join(pp, '0', 'verdict'),
          '// divergenceGuard: how the run that started at 0 ended\n'
          'outcome         failed;\n'
          'time            0.00020000000000000001;\n'
          'check           Courant;\n'
          'message         "the gas Courant number 12 exceeds maxCourant 10";\n'
          'cause           "reduce deltaT; or \\"lower\\" n_p";\n')
    v = foamio.read_verdict(case)
    assert v['outcome'] == 'failed' and v['check'] == 'Courant'
    assert float(v['time']) == 2e-4
    assert v['message'] == 'the gas Courant number 12 exceeds maxCourant 10'
    assert v['cause'] == 'reduce deltaT; or "lower" n_p'
    # a later part that was killed leaves no verdict: none for the run
    os.makedirs(os.path.join(pp, '0.1'))
    assert foamio.read_verdict(case) is None
    assert foamio.read_verdict(str(tmp_path/'empty')) is None


def test_ascii_fields(tmp_path):
    path = str(tmp_path/'alpha.air')
    write(path, 'FoamFile\n{\n    class volScalarField;\n}\n'
          '/* a comment */\ninternalField   nonuniform List<scalar>\n'
          '3\n(\n0.4\n0.5 // a remark\n1e-1\n)\n;\n'
          'boundaryField { }\n')
    assert foamio.read_internal(path) == [0.4, 0.5, 0.1]
    write(path, 'internalField   uniform 0.45;\n')
    assert foamio.read_internal(path, 4) == [0.45]*4


def test_a_time_counts_once_it_holds_a_field(tmp_path):
    """The cloud writes its uniform/ folder into a write time during the
    step, before the solver flags the write: the sweep must not take such a
    time for a written one (it would stop the run and continue from a time
    holding no fields)."""
    run = Run(str(tmp_path), '1', 'quick', 28, 200, 'none', 1000, 1.0, 0.5,
              0.1, 1e-3)
    case = run.case
    write(os.path.join(case, '0', 'U.air'), '')
    write(os.path.join(case, '0.1', 'U.air'), '')
    write(os.path.join(case, '0.2', 'uniform', 'lagrangian', 'kinematicCloud',
                       'kinematicCloudOutputProperties'), '')
    assert run._written() == (0.1, False)
    write(os.path.join(case, 'writeInProgress'), '0.2\n')
    write(os.path.join(case, '0.2', 'alpha.air'), '')
    assert run._written() == (0.2, True)


def test_window_halves_from_field_averages(tmp_path):
    """fieldAverage's mean from t0 at the end (3 s) and at the written time
    nearest the middle (2 s): the second half's mean follows from the two
    (0.5 over 1-3 s and 0.4 over 1-2 s give 0.6 over 2-3 s)."""
    from scaledmppic.bedstats import WindowMeans
    case = str(tmp_path)
    for t, m in (('1', 0.9), ('1.5', 0.3), ('2', 0.4), ('2.5', 0.45),
                 ('3', 0.5)):
        write(os.path.join(case, t, 'alpha.airMean'),
              'internalField nonuniform List<scalar> 2(%g %g);\n' % (m, 2*m))
    w = WindowMeans(case, 1.0, 3.0)
    assert w.mid == '2' and w.end == '3'
    whole, first, second = w.halves('alpha.air')
    assert list(whole) == [0.5, 1.0] and list(first) == [0.4, 0.8]
    assert abs(second[0] - 0.6) < 1e-12 and abs(second[1] - 1.2) < 1e-12
    with pytest.raises(ValueError, match='no time 4 written'):
        WindowMeans(case, 1.0, 4.0)


def binary_file(path, cls, body):
    header = (b'FoamFile\n{\n    version 2.0;\n    format binary;\n'
              b'    arch "LSB;label=32;scalar=64";\n    class ' + cls
              + b';\n    object x;\n}\n')
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, 'wb') as f:
        f.write(header + body)


def test_binary_fields(tmp_path):
    """Binary fields as OpenFOAM writes them: N(<little-endian doubles>),
    a vector list as 3 doubles a value, a lagrangian field after the
    header; a uniform internal field stays text."""
    import struct
    path = str(tmp_path/'alpha.air')
    values = [0.4, 0.55, 1.0/3.0]
    binary_file(path, b'volScalarField',
                b'dimensions [0 0 0 0 0 0 0];\ninternalField nonuniform '
                b'List<scalar> 3(' + struct.pack('<3d', *values) + b')\n;\n'
                b'boundaryField { }\n')
    assert foamio.read_internal(path) == values
    path = str(tmp_path/'U.air')
    vec = [(1.0, 2.0, 3.0), (-0.5, 0.0, 1e-300)]
    binary_file(path, b'volVectorField',
                b'internalField nonuniform List<vector> 2('
                + struct.pack('<6d', *[c for v in vec for c in v]) + b');\n')
    assert foamio.read_internal(path) == vec
    binary_file(path, b'volVectorField',
                b'internalField   uniform (0 0.1 0);\n')
    assert foamio.read_internal(path, 2) == [(0.0, 0.1, 0.0)]*2
    path = str(tmp_path/'d')
    binary_file(path, b'scalarField',
                b'\n2(' + struct.pack('<2d', 1.9e-4, 2e-4) + b')\n')
    assert foamio.read_cloud_field(path) == [1.9e-4, 2e-4]
    # a list cut short is an error, not a shorter field
    binary_file(path, b'scalarField',
                b'\n3(' + struct.pack('<2d', 1.9e-4, 2e-4) + b')\n')
    with pytest.raises(ValueError, match='not closed'):
        foamio.read_cloud_field(path)


def test_a_fixed_step_that_does_not_divide_the_end_counts_complete():
    """A run at a fixed 1.05e-3 s to 7 s ends at 7.00035 s (OpenFOAM stops
    within half a step of the end): complete. A run that stopped a step
    short is not, and neither is any miss with the adaptive step, which
    lands on the end time."""
    assert sweep.reached_end(7.00035, 7.0, 1.05e-3)
    assert not sweep.reached_end(7.0 - 1.05e-3, 7.0, 1.05e-3)
    assert sweep.reached_end(7.0, 7.0, None)
    assert not sweep.reached_end(7.00035, 7.0, None)


def test_the_solids_flux_is_the_displacements_where_written(tmp_path):
    """runmeasures takes v_p from the displacement flux when the run wrote
    its average, from the parcel-velocity flux of a run made before, and
    names both when neither is there."""
    from scaledmppic import runmeasures as rm
    t = tmp_path / '5'
    t.mkdir()
    with pytest.raises(ValueError) as e:
        rm.solids_flux_field(str(tmp_path), '5')
    assert 'alphasUDisplacement or kinematicCloud:alphasU' in str(e.value)
    (t / 'kinematicCloud:alphasUMean').write_text('')
    assert rm.solids_flux_field(str(tmp_path), '5') == 'kinematicCloud:alphasU'
    (t / 'kinematicCloud:alphasUDisplacementMean').write_text('')
    assert (rm.solids_flux_field(str(tmp_path), '5')
            == 'kinematicCloud:alphasUDisplacement')


def test_a_variant_s_own_setting_or_none(tmp_path):
    write(str(tmp_path/'system'/'caseSettings'),
          'nx 28;\nquick  // coarse\n{\n    nx 28;\n}\n'
          'full            // the paper\'s grid\n{\n    nx 70;\n'
          '    nParticle       400;   // its own n_p\n}\n')
    assert foamio.variant_setting(str(tmp_path), 'full', 'nParticle') == 400
    assert foamio.variant_setting(str(tmp_path), 'quick', 'nParticle') is None
    assert foamio.variant_setting(str(tmp_path), 'quick', 'nx') == 28
    with pytest.raises(SystemExit) as e:
        foamio.variant_setting(str(tmp_path), 'fine', 'nx')
    assert 'no fine variant' in str(e.value)


@pytest.mark.parametrize('bed', ['bubblingBed1', 'bubblingBed2'])
def test_the_paper_s_grid_holds_a_dozen_parcels_a_cell(bed):
    """The full variant's own n_p puts about 12 parcels in a packed cell
    (alphaS/phi_1, phi_1 = n_p V_p / V_cell on the paper's cells), what bed
    1 bubbled at there, well within the supported phi_1 0.2; the case's own
    n_p (the quick grid's) would fill more than 0.2."""
    case = os.path.join(sweep.ROOT, 'tutorials', bed)
    d = foamio.particle_diameter(case)
    s = lambda key: foamio.case_setting(case, key)
    cell = (s('width')/foamio.variant_setting(case, 'full', 'nx')
            * s('height')/foamio.variant_setting(case, 'full', 'ny')
            * s('depth'))
    fill = lambda n_p: n_p*3.141592653589793/6*d**3/cell
    own = foamio.dict_number(os.path.join(case, 'constant',
                                          'cloudProperties'), 'nParticle')
    full = foamio.variant_setting(case, 'full', 'nParticle')
    packed = foamio.dict_number(os.path.join(case, 'system', 'packedBedDict'),
                                'alphaS')
    print('%s: n_p %g fills phi_1 %.3f, %.1f parcels a packed cell; n_p %g '
          'fills %.3f' % (bed, full, fill(full), packed/fill(full), own,
                          fill(own)))
    assert 11 <= packed/fill(full) <= 13
    assert fill(full) <= 0.2 < fill(own)
