# -----------------------------------------------------------------------------
# Runs are named by their mesh's blocks: the same cells on one block and on
# alternating columns (caseSettings' meshBlocks) are runs of their own in
# every study that keeps results, and one block keeps the names runs had
# before the meshes were named.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import argparse

import pytest

from scaledmppic import foamcase as fc
from scaledmppic.studies import coalescencestudy as cs
from scaledmppic.studies import lateralseeding, sweep


def bed_case(path, blocks):
    """A case folder whose caseSettings says meshBlocks blocks (None: says
    nothing)."""
    (path/'system').mkdir(parents=True)
    (path/'system'/'caseSettings').write_text(
        '' if blocks is None else 'nx 21;\nmeshBlocks      %s;  // why\n' % blocks)
    return str(path)


@pytest.mark.parametrize('blocks, want', [(None, 'single'), ('single', 'single'),
                                          ('alternatingColumns',
                                           'alternatingColumns')])
def test_the_mesh_blocks_are_read_from_case_settings(tmp_path, blocks, want):
    case = bed_case(tmp_path/'c', blocks)
    assert fc.mesh_blocks(case) == want
    assert fc.mesh_tag(fc.mesh_blocks(case)) == \
        ('' if want == 'single' else '-' + want)


def test_an_unknown_mesh_is_refused_with_what_is_allowed(tmp_path):
    case = bed_case(tmp_path/'c', 'checkerboard')
    with pytest.raises(fc.RunError) as e:
        fc.mesh_blocks(case)
    assert 'caseSettings: meshBlocks checkerboard: allowed single or ' \
        'alternatingColumns' in str(e.value)


@pytest.fixture
def tutorials(tmp_path, monkeypatch):
    """bed 'reference' on one block, 'referenceWide' on alternating
    columns (absolute paths in TUTORIALS stand for themselves)."""
    monkeypatch.setitem(sweep.TUTORIALS, 'reference',
                        bed_case(tmp_path/'one', 'single'))
    monkeypatch.setitem(sweep.TUTORIALS, 'referenceWide',
                        bed_case(tmp_path/'columns', 'alternatingColumns'))
    monkeypatch.setitem(sweep.TUTORIALS, '1',
                        bed_case(tmp_path/'bed1', 'alternatingColumns'))


def sweep_run(bed):
    return sweep.Run('/runs', bed, 'quick', 21, 50, 'none', 27, 12, 2, 0.05,
                     None, seed=1, keep='/kept')


def test_a_sweep_run_names_a_mesh_other_than_one_block(tutorials):
    one, columns = sweep_run('reference'), sweep_run('referenceWide')
    assert one.case == '/runs/reference-quick-21x50/none-np27-seed1'
    assert columns.case == \
        '/runs/referenceWide-quick-21x50-alternatingColumns/none-np27-seed1'
    assert columns.kept_file == ('/kept/referenceWide-quick-21x50-'
                                 'alternatingColumns/none-np27-seed1/result.json')
    assert 'alternatingColumns' in columns.label()
    assert 'alternatingColumns' not in one.label()


def test_a_coalescence_case_names_the_tutorial_s_mesh(tutorials, tmp_path):
    a = argparse.Namespace(bed='1', variant='quick', model='similarity',
                           np=1000, time=cs.TIME, statsFrom=cs.STATS_FROM,
                           window=2.0, runs=str(tmp_path/'r'),
                           out=str(tmp_path/'o'))
    assert cs.Case(a, 'tutorial', 2).name == \
        'bed1-quick-alternatingColumns-similarity-np1000-tutorial-seed2'


def test_a_lateral_seeding_run_names_its_mesh():
    assert lateralseeding.run_label('fastGas', 1) == 'fastGas'
    assert lateralseeding.run_label('fastGas', 3, 'single') == 'fastGas-seed3'
    assert lateralseeding.run_label('fastGas', 3, 'alternatingColumns') == \
        'fastGas-seed3-alternatingColumns'


def test_a_case_of_unknown_mesh_is_a_usage_error_of_the_sweep(tmp_path):
    """validation/Allrun -case names the case's bad meshBlocks in its usage
    error, before any run is made."""
    from scaledmppic.commands import UsageError
    from scaledmppic.studies import runsweep
    a = argparse.Namespace(
        runs=str(tmp_path/'runs'), out=None, variant=None, bed='reference',
        case=bed_case(tmp_path/'bad', 'checkerboard'), ranks=1, jobs=1,
        hours=None, models=['none'], deltaT=[], seeds=[1])
    with pytest.raises(UsageError) as e:
        runsweep.run(a)
    assert 'meshBlocks checkerboard: allowed single or alternatingColumns' \
        in str(e.value)
    assert not (tmp_path/'runs').exists()
