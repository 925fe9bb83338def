# -----------------------------------------------------------------------------
# The model sets the bed-physics studies compare (scaledmppic.modelsets, for
# validation/lateralSeeding and validation/coalescenceStudy): each changes
# one thing of a copy of a tutorial, keeps the gas flow, and stops with a
# message naming the file when the case is not the tutorial it edits.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import json
import os
import re
import shutil

import numpy as np
import pytest

from scaledmppic import ROOT
from scaledmppic import columnmesh
from scaledmppic import modelsets as ms
from scaledmppic.studies import coalescencestudy, lateralseeding

TUTORIAL = os.path.join(ROOT, 'tutorials', 'referenceBed')
BED1 = os.path.join(ROOT, 'tutorials', 'bubblingBed1')


@pytest.fixture
def case(tmp_path):
    c = tmp_path / 'bed'
    shutil.copytree(TUTORIAL, c)
    return str(c)


def text(case, *path):
    return open(os.path.join(case, *path)).read()


def inlet_values(case):
    m = re.search(r'nonuniform List<vector> (\d+)\((.*?)\);',
                  text(case, '0.orig', 'U.air'))
    n = int(m.group(1))
    v = [float(x) for x in re.findall(r'\(0 ([-0-9.e]+) 0\)', m.group(2))]
    assert len(v) == n
    return np.array(v)


def test_orifices_close_two_faces_of_three_and_keep_the_flow(case):
    ms.orifices(case)
    v = inlet_values(case)
    assert len(v) == 21
    assert np.isclose(v.mean(), 1.0)             # inletVelocity 1.0
    open_ = np.flatnonzero(v > 0)
    assert list(open_) == [1, 4, 7, 10, 13, 16, 19]
    assert np.allclose(v[open_], 3.0)
    assert np.allclose(v, v[::-1])               # symmetric about the middle


def test_orifices_on_an_even_grid_keep_the_mean():
    f = ms.orifice_factors(40)
    assert np.isclose(f.mean(), 1.0)
    assert 20 in np.flatnonzero(f)               # the middle face is open
    assert set(np.diff(np.flatnonzero(f))) == {3}


def test_the_inlet_profile_keeps_the_flow_within_its_amplitude(case):
    ms.inlet_profile(case)
    v = inlet_values(case)
    assert np.isclose(v.mean(), 1.0, atol=1e-6)
    assert 0.75 < v.min() < v.max() < 1.25 and v.std() > 0.05


def test_wall_friction_changes_the_walls_only(case):
    ms.wall_friction(case)
    t = text(case, 'constant', 'cloudProperties')
    assert 'walls   { type rebound; e 0.97; mu 0.09; }' in t
    assert 'inlet   { type rebound; e 1; mu 0; }' in t


def test_isotropy_damping_adds_both_models(case):
    ms.isotropy_damping(case)
    t = text(case, 'constant', 'cloudProperties')
    assert 'isotropyModel   stochastic;' in t
    assert 'dampingModel    relaxation;' in t
    assert 'type        nonEquilibrium;' in t
    assert 'isotropyModel   none;' not in t and 'dampingModel    none;' not in t


def test_a_case_that_is_not_the_tutorial_stops_with_the_file_named(case):
    ms.isotropy(case)
    with pytest.raises(SystemExit) as e:
        ms.isotropy(case)                        # no "isotropyModel none" left
    assert 'cloudProperties' in str(e.value)
    assert 'isotropyModel   none;' in str(e.value)


def test_the_bed_candidates_set_every_variant_of_the_settings(case):
    ms.wide_bed(case)
    t = text(case, 'system', 'caseSettings')
    assert len(re.findall(r'(?m)^\s*nx\s+40;', t)) == 2   # top and quick
    assert not re.search(r'(?m)^\s*nx\s+21;', t)
    assert re.search(r'(?m)^width\s+0.2;', t)
    ms.fast_gas(case)
    assert re.search(r'(?m)^inletVelocity\s+1.5;',
                     text(case, 'system', 'caseSettings'))
    with pytest.raises(SystemExit) as e:
        ms.set_settings(case, noSuchKey=1)
    assert 'noSuchKey' in str(e.value) and 'caseSettings' in str(e.value)


@pytest.fixture
def bed1(tmp_path):
    c = tmp_path / 'bed1'
    shutil.copytree(BED1, c)
    return str(c)


def test_explicit_isotropy_is_openfoams_goldschmidt_set(bed1):
    ms.explicit_isotropy(bed1)
    t = text(bed1, 'constant', 'cloudProperties')
    assert 'packingModel    explicit;' in t
    assert 'isotropyModel   stochastic;' in t
    assert not re.search(r'alphaPacked\s+0\.6;', t)
    assert len(re.findall(r'alphaPacked\s+0\.65;', t)) >= 4  # stresses + isotropy


def test_the_averaging_and_solids_fraction_changes(bed1):
    ms.cell_solids(bed1)
    ms.basic_averaging(bed1)
    t = text(bed1, 'constant', 'cloudProperties')
    assert 'solidsFraction  cell;' in t and 'averagingMethod basic;' in t
    with pytest.raises(SystemExit):
        ms.cell_solids(bed1)                     # already changed


def stress_constants(t):
    return [(float(p), float(b)) for p, b in re.findall(
        r'pSolid\s+([-.0-9eE]+);\s*beta\s+([-.0-9eE]+);', t)]


def test_the_solid_stress_constants_change_in_every_stress(bed1):
    before = text(bed1, 'constant', 'cloudProperties')
    assert stress_constants(before) == [(10, 2)]*3
    ms.solid_stress(bed1, pSolid=1)
    assert stress_constants(text(bed1, 'constant', 'cloudProperties')) \
        == [(1, 2)]*3
    ms.solid_stress(bed1, beta=3)
    after = text(bed1, 'constant', 'cloudProperties')
    assert stress_constants(after) == [(1, 3)]*3
    # nothing else moved: only the six numbers differ
    assert re.sub(r'(pSolid|beta)\s+[.0-9]+;', '', before) \
        == re.sub(r'(pSolid|beta)\s+[.0-9]+;', '', after)
    with pytest.raises(ValueError) as e:
        ms.solid_stress(bed1, alphaPacked=0.65)
    assert 'alphaPacked' in str(e.value)


def test_the_drag_exponent_changes_once_and_names_an_edited_case(bed1):
    ms.drag_exponent(bed1)
    t = text(bed1, 'constant', 'cloudProperties')
    assert re.findall(r'WenYuExponent\s+([.0-9]+);', t) == ['2.65']
    with pytest.raises(SystemExit) as e:
        ms.drag_exponent(bed1)                   # already changed
    assert 'WenYuExponent' in str(e.value) and 'cloudProperties' in str(e.value)


def test_the_sub_grid_drag_includes_the_two_phase_table(bed1):
    ms.two_phase_hd(bed1)
    t = text(bed1, 'constant', 'cloudProperties')
    block = re.search(r'HdModel\s*\{([^{}]*)\}', t).group(1)
    assert re.search(r'(?m)^\s*#include "HdTwoPhase"', block)
    assert not re.search(r'(?m)^\s*(type\s+constant|value\s)', block)
    with pytest.raises(SystemExit) as e:
        ms.two_phase_hd(bed1)                    # already changed
    assert 'cloudProperties' in str(e.value)
    os.remove(os.path.join(bed1, 'constant', 'HdTwoPhase'))
    with pytest.raises(SystemExit) as e:
        ms.two_phase_hd(bed1)                    # no table to include
    assert 'HdTwoPhase' in str(e.value)


def test_the_mirrored_mesh_is_the_same_block_turned_about_the_vertical(bed1):
    """Vertex i of the turned block is vertex i of the tutorial's at x ->
    width - x, z -> depth - z (a rotation: the block stays right-handed),
    and the patches' faces name the same vertices."""
    def vertices(c):
        t = text(c, 'system', 'blockMeshDict')
        block = t[t.index('vertices'):t.index(');', t.index('vertices'))]
        return re.findall(r'\(([^()]*)\)', block)
    before = vertices(bed1)
    ms.mirrored_mesh(bed1)
    after = vertices(bed1)
    turn = {'0': '$width', '$width': '0', '$depth': '0'}
    for b, a in zip(before, after):
        x, y, z = b.split()
        assert a.split() == [turn[x], y, '$depth' if z == '0' else turn[z]]
    with pytest.raises(SystemExit) as e:
        ms.mirrored_mesh(bed1)                   # already turned
    assert 'blockMeshDict' in str(e.value)


def test_alternating_columns_turn_every_second_block(bed1):
    """One block a column (28 on the quick grid), its first vertex at the
    column's left front for even columns and at its right back for odd
    ones (turned half a turn about the vertical), the patches' faces one
    per block (two for frontAndBack, one wall at each side)."""
    ms.alternating_columns(bed1)
    assert "meshBlocks      alternatingColumns;" in text(bed1, 'system',
                                                         'caseSettings')
    t = open(columnmesh.write(bed1)).read()
    body = t[t.index('vertices'):]
    verts = [tuple(float(c) for c in m.split()) for m in re.findall(
        r'^\s*\(([-0-9.e]+ [-0-9.e]+ [-0-9.e]+)\)\s*$',
        body[:body.index('blocks')], re.M)]
    hexes = [[int(i) for i in m.split()] for m in re.findall(
        r'hex \(([0-9 ]+)\) \(1 200 1\)', t)]
    assert len(verts) == 4*29 and len(hexes) == 28
    dx = 0.14/28
    for i, hx in enumerate(hexes):
        x0, _, z0 = verts[hx[0]]
        want = (i*dx, 0) if i % 2 == 0 else ((i + 1)*dx, 0.002)
        assert abs(x0 - want[0]) < 1e-12 and abs(z0 - want[1]) < 1e-12, i
    def patch(name):
        block = body[body.index(name):]
        block = block[block.index('faces'):block.index(');')]
        return re.findall(r'\(([0-9 ]+)\)', block)
    assert [len(patch(n)) for n in ('inlet', 'outlet', 'walls',
                                    'frontAndBack')] == [28, 28, 2, 56]
    with pytest.raises(SystemExit) as e:
        ms.alternating_columns(bed1)             # already changed
    assert 'caseSettings' in str(e.value)


def test_alternating_columns_follow_the_grid_and_refuse_one_column(bed1):
    """The blocks are written for whatever grid caseSettings holds (the
    full variant's 70 columns too); one column cannot alternate."""
    settings = os.path.join(bed1, 'system', 'caseSettings')
    ms.replace_once(settings, 'nx              28;', 'nx              70;')
    t = open(columnmesh.write(bed1)).read()
    assert len(re.findall(r'hex \(', t)) == 70
    ms.replace_once(settings, 'nx              70;', 'nx              1;')
    with pytest.raises(ValueError, match='nx 1'):
        columnmesh.write(bed1)


EDITED = ('constant/cloudProperties', '0.orig/U.air', 'system/caseSettings',
          'system/blockMeshDict')


def unchanged(candidates, tutorial, tmp_path):
    """The candidates whose change leaves a copy of tutorial as it was."""
    out = []
    for name, change in candidates.items():
        c = tmp_path / name
        shutil.copytree(tutorial, c)
        if change:
            change(str(c))
            if all(text(str(c), f) == text(tutorial, f) for f in EDITED):
                out.append(name)
    return out


def test_every_candidate_edits_its_tutorial(tmp_path):
    assert unchanged(lateralseeding.CANDIDATES, TUTORIAL,
                     tmp_path / 'lateral') == []
    assert unchanged(coalescencestudy.CANDIDATES, BED1,
                     tmp_path / 'coalescence') == []


def test_the_seed_changes_the_packed_bed_only(case):
    before = text(case, 'system', 'packedBedDict')
    ms.packed_bed_seed(case, 7)
    after = text(case, 'system', 'packedBedDict')
    assert re.search(r'(?m)^seed\s+7;', after)
    assert before.replace(re.search(r'(?m)^seed\s+\d+;', before).group(0),
                          'seed            7;') == after


def test_walls_without_a_rebound_entry_are_named(case):
    path = os.path.join(case, 'constant', 'cloudProperties')
    t = text(case, 'constant', 'cloudProperties')
    open(path, 'w').write(t.replace('walls   { type rebound;',
                                    'walls   { type stick;'))
    with pytest.raises(ValueError) as e:
        ms.set_walls(case, 0.9, 0.1)
    assert 'cloudProperties' in str(e.value)


def test_lateral_seeding_names_a_seeded_run_and_reads_old_results(tmp_path):
    """Seed 1 keeps the folder the first runs had; a result kept without
    a seed is seed 1's."""
    assert lateralseeding.run_label('fastGas', 1) == 'fastGas'
    assert lateralseeding.run_label('fastGas', 3) == 'fastGas-seed3'
    for label, seed in (('fastGas', None), ('fastGas-seed3', 3),
                        ('tutorial', None)):
        os.makedirs(tmp_path / label)
        r = dict(candidate=label.split('-')[0], from_s=1.0, to_s=3.0)
        if seed:
            r['seed'] = seed
        json.dump(r, open(tmp_path / label / 'result-1-3.json', 'w'))
    every = lateralseeding.kept_results(str(tmp_path))
    assert [(r['candidate'], r['seed']) for r in every] == [
        ('tutorial', 1), ('fastGas', 1), ('fastGas', 3)]
