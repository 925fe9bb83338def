# -----------------------------------------------------------------------------
# The reference study's runs by exponent (-models power:M): each exponent a
# run name of its own, its folder and its results' method, and the exponent
# read back from the name in summary.csv.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import argparse

import pytest

from scaledmppic.commands import UsageError
from scaledmppic.studies import reference, runsweep, sweep


def test_a_power_run_is_named_by_its_exponent():
    assert sweep.power_label(0.5) == 'power-m0.5'
    assert sweep.power_label(2) == 'power-m2'
    assert sweep.scaling_model('power-m1.5') == ('power', 1.5)
    assert sweep.scaling_model('none') == ('none', 0.0)
    assert sweep.scaling_model('similarity') == ('similarity', 1.0)
    assert sweep.scaling_model('power') == ('power', None)   # the case's own
    r = sweep.Run('/runs', 'reference', 'quick', 21, 50, 'power-m0.5', 27, 12,
                  2, 0.05, None, seed=1, keep='/kept')
    s = sweep.Run('/runs', 'reference', 'quick', 21, 50, 'power-m2', 27, 12,
                  2, 0.05, None, seed=1, keep='/kept')
    assert r.case.endswith('reference-quick-21x50/power-m0.5-np27-seed1')
    assert r.case != s.case and r.kept_file != s.kept_file


def test_the_summary_reads_the_exponent_from_the_method():
    assert reference.exponent_of('none') == 0
    assert reference.exponent_of('similarity') == 1
    assert reference.exponent_of('power-m1.5') == 1.5
    assert reference.exponent_of('power-m2') == 2
    assert reference.exponent_of('reference') == ''
    assert reference.name_of('power-m1.5') == 'power m 1.5'
    assert reference.name_of('none') == 'classic (none)'


def options(models):
    return argparse.Namespace(
        runs='runs', out=None, variant=None, bed='reference', case=None,
        ranks=1, jobs=1, hours=None, models=models, deltaT=[], seeds=[1, 2, 3])


@pytest.mark.parametrize('models', [['power:-1'], ['power:x'], ['none:0.5'],
                                    ['linear']])
def test_a_bad_model_or_exponent_is_refused(models):
    with pytest.raises(UsageError) as e:
        runsweep.run(options(models))
    assert 'power:M' in str(e.value)


def test_a_reference_case_copy_has_raw_runs_of_its_own(tmp_path):
    """A -case copy of a reference bed on the tutorial's grid has the
    tutorial's run folders (reference-quick-21x50/similarity-np64-seed1):
    its raw runs go to runs/case-<the copy's name>, so that a finished run
    of the tutorial or of another copy is never taken for its own."""
    case = tmp_path/'referenceBed-turned'
    (case/'system').mkdir(parents=True)
    (case/'system'/'caseSettings').write_text('')
    a = options(['linear'])          # refused after the folders are set
    a.case, a.runs = str(case) + '/', str(tmp_path/'runs')
    with pytest.raises(UsageError):
        runsweep.run(a)
    assert a.runs == str(tmp_path/'runs'/'case-referenceBed-turned')
    assert runsweep.case_runs('/r', '/x/referenceBed') != \
        runsweep.case_runs('/r', '/y/referenceBed-mirrored')


@pytest.mark.parametrize('flag', ['timestepOf', 'exponentOf', 'referenceOf'])
def test_report_folders_of_other_runs_need_a_reference_bed(flag, tmp_path):
    """-timestepOf, -exponentOf and -referenceOf feed tables that only the
    reference beds' reports have: on a bed sweep they are refused, and so
    is a folder that does not exist, rather than silently ignored."""
    a = options(['none'])
    a.bed = '1'
    setattr(a, flag, [str(tmp_path)])
    with pytest.raises(UsageError) as e:
        runsweep.run(a)
    assert '-' + flag in str(e.value) and 'reference' in str(e.value)
    a = options(['none'])
    setattr(a, flag, [str(tmp_path/'missing')])
    with pytest.raises(UsageError) as e:
        runsweep.run(a)
    assert 'no such report folder' in str(e.value)
