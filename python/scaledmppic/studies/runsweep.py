# -----------------------------------------------------------------------------
# scaledmppic.studies.runsweep: what validation/runSweep does (its header lists the
# options and what it writes).
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import os
from .. import foamcase as fc
from .. import foamio
from . import sweep
from . import sweepreport
from . import reference
from ..commands import UsageError
from .. import ROOT

HERE = os.path.join(ROOT, 'validation')

# The sweeps (n_p from the smallest the budget allows up past the classic
# method's failure; doc/physics.md section 5: phi_1 above ~0.2 fails).
# seeded: the n_p run with every -seeds (the others with the first), each
# run at the adaptive step unless -deltaT gives one, results kept with the
# report; heights: the lateral profiles of the block statistics
# (scaledmppic.runmeasures). Unseeded sweeps run at the variant's fixed
# deltaT (or -deltaT).
SWEEPS = {
    # bed 1 quick with the reference study's statistics: 10 s of averages,
    # 3 seeds at one small and one large n_p, the adaptive step, kept results
    ('1', 'quick'): dict(np=[250, 500, 1000, 2000, 4000], time=12,
                         statsFrom=2, sample=0.05, seeded=[1000, 4000],
                         heights=[0.3, 0.5]),
    ('2', 'quick'): dict(np=[2000, 4000, 8000], time=5,
                         statsFrom=2, sample=0.05),
    ('1', 'full'): dict(np=[10, 25, 50, 100, 200, 400, 800], time=25,
                        statsFrom=10, sample=0.1),
    ('2', 'full'): dict(np=[10, 50, 100, 400, 1200, 2400], time=25,
                        statsFrom=10, sample=0.1),
    # n_p 1 (k = 1: both methods are the same model) once, for both; up to
    # k d_p = the cell at n_p 343 (phi_1 0.49); seeds at every n_p (the
    # runs past n_p 8 cost minutes); the adaptive step
    ('reference', 'quick'): dict(np=[1, 8, 27, 64, 125, 343], time=12,
                                 statsFrom=2, sample=0.05,
                                 seeded=[1, 8, 27, 64, 125, 343],
                                 heights=[0.02, 0.04]),
    # the second reference bed (wider, 3 U_mf): up to the largest n_p with
    # phi_1 <= 0.2 (125: 0.18)
    ('referenceWide', 'quick'): dict(np=[1, 8, 27, 64, 125], time=12,
                                     statsFrom=2, sample=0.05,
                                     seeded=[1, 8, 27, 64, 125],
                                     heights=[0.02, 0.04]),
}
# the beds of the reference study (both methods against their n_p 1)
REFERENCE_BEDS = ('reference', 'referenceWide')


def variant_setting(bed, variant, key):
    """A value of the tutorial's quick or full variant (caseSettings; a
    ValueError naming it when the variant does not set it)."""
    case = sweep.tutorial_dir(bed)
    value = foamio.variant_setting(case, variant, key)
    if value is None:
        raise ValueError('%s missing in the %s variant of %s/system/'
                         'caseSettings' % (key, variant, case))
    return value


def case_runs(runs, case):
    """Where the raw runs of a -case copy go: runs/case-<its folder's
    name>."""
    return os.path.join(runs, 'case-' + os.path.basename(os.path.normpath(case)))


def reference_runs(a, variant):
    """The reference study's runs: n_p 1 once (the classic method's
    folder; at k = 1 both methods are the same model), every other n_p for
    each method, seeded where the study wants a spread; the adaptive step
    unless -deltaT gives one; no refined stability grid (the failures of the
    sweep itself are the study's stability map)."""
    if a.case:
        sweep.TUTORIALS[a.bed] = os.path.abspath(a.case)
    spec = dict(SWEEPS[(a.bed, variant)])
    for key in ('np', 'time', 'statsFrom', 'sample'):
        if getattr(a, key) is not None:
            spec[key] = getattr(a, key)
    nx = int(variant_setting(a.bed, variant, 'nx'))
    ny = int(variant_setting(a.bed, variant, 'ny'))
    keep = os.path.join(a.out, 'runs')
    runs = []
    for n_p in spec['np']:
        for model in (['none'] if n_p == 1 else a.models):
            seeds = a.seeds if n_p in spec['seeded'] else a.seeds[:1]
            # n_p 1, the reference, at its own step (-deltaT reference=DT)
            dt = a.given_dt.get('reference' if n_p == 1 else model)
            for seed in seeds:
                # a run at a fixed step is a run of its own: its folder
                # and kept result name the step
                runs.append(sweep.Run(a.runs, a.bed, variant, nx, ny,
                                      model, n_p, spec['time'],
                                      spec['statsFrom'], spec['sample'], dt,
                                      a.ranks, seed=seed, keep=keep,
                                      heights=spec['heights'],
                                      suffix='' if dt is None
                                      else '-dt%g' % dt))
    # the first seed of every n_p first (n_p 1 leading: every error is
    # measured against it), then the cheap seeds, the n_p 1 seeds last
    runs.sort(key=lambda r: (r.seed != a.seeds[0],
                             r.seed != a.seeds[0] and r.n_p == 1, r.n_p))
    return runs




def run(a):
    """validation/runSweep: what the command does with its options a."""
    # the caller's relative paths, whatever folder the runs work in
    a.runs = os.path.abspath(a.runs)
    a.out = os.path.abspath(a.out) if a.out else None
    variant = a.variant or 'quick'
    if a.bed in REFERENCE_BEDS and variant != 'quick':
        raise UsageError('-bed %s has only the quick variant' % a.bed)
    for flag in ('timestepOf', 'exponentOf', 'referenceOf'):
        # report folders read beside -out's own runs: only the reference
        # beds' reports have the tables they feed
        folders = getattr(a, flag, None) or []
        if folders and a.bed not in REFERENCE_BEDS:
            raise UsageError('-%s: only with a reference bed (-bed %s), not '
                             '-bed %s' % (flag, ' or -bed '.join(REFERENCE_BEDS),
                                          a.bed))
        for d in folders:
            if not os.path.isdir(d):
                raise UsageError('-%s %s: no such report folder' % (flag, d))
    if a.case and not os.path.isfile(os.path.join(a.case, 'system',
                                                   'caseSettings')):
        raise UsageError('-case %s: not a bed case (no system/caseSettings)' % a.case)
    if a.case:
        try:                  # its mesh names its runs (sweep.Run)
            fc.mesh_blocks(a.case)
        except fc.RunError as e:
            raise UsageError('-case %s' % e)
    if a.case and a.bed in REFERENCE_BEDS:
        # a changed bed on the tutorial's grid has the tutorial's run
        # folders: its raw runs go to a folder named by the case, so that
        # neither is ever taken for the other
        a.runs = case_runs(a.runs, a.case)
    if a.case and a.bed not in REFERENCE_BEDS:
        # a changed bed: its results must not mix with the tutorial's
        if a.bed == 'both':
            raise UsageError('-case: give one bed (-bed 1 or -bed 2)')
        if a.out is None:
            raise UsageError('-case with -bed %s needs -out (the report folder of '
                     'the changed bed)' % a.bed)
        sweep.TUTORIALS[a.bed] = os.path.abspath(a.case)
        if a.runs == os.path.join(HERE, 'runs'):
            a.runs = os.path.join(os.path.abspath(a.out), 'raw')
    if a.out is None:
        a.out = (os.path.join(HERE, 'report', a.bed)
                 if a.bed in REFERENCE_BEDS else
                 os.path.join(HERE, 'report', 'sweep',
                              '%s-bed%s' % (variant, a.bed)))
    if a.ranks < 1:
        raise UsageError('-ranks needs a positive whole number')
    if sweep.budget_error(a.jobs, a.hours):
        raise UsageError(sweep.budget_error(a.jobs, a.hours))
    for i, m in enumerate(a.models):
        name, colon, value = m.partition(':')
        try:
            exponent = float(value) if colon else 0.0
        except ValueError:
            exponent = -1.0
        if name not in ('none', 'similarity', 'power') or (
                colon and (name != 'power' or not 0 <= exponent < 1e3)):
            raise UsageError('-models: unknown scaling model %s (none, similarity, '
                     'power, or power:M with an exponent M >= 0)' % m)
        if colon:
            a.models[i] = sweep.power_label(exponent)
    beds = ['1', '2'] if a.bed == 'both' else [a.bed]
    given_dt = {}               # model -> the sweep grid's deltaT (-deltaT)
    for token in a.deltaT:
        model, _, value = token.rpartition('=')
        try:
            dt = float(value)
        except ValueError:
            dt = -1.0
        # reference=DT: the reference study's n_p 1 runs
        named = a.models + (['reference'] if a.bed in REFERENCE_BEDS else [])
        if not dt > 0 or (model and model not in named):
            raise UsageError('-deltaT %s: give a time step in s (e.g. 5e-4), for every '
                     'model, or MODEL=DT with MODEL one of %s'
                     % (token, ' '.join(named)))
        for m in ([model] if model else named):
            given_dt[m] = dt
    a.given_dt = given_dt

    runs = []
    if a.bed in REFERENCE_BEDS:
        beds = []
        runs = reference_runs(a, variant)
    for bed in beds:
        spec = dict(SWEEPS[(bed, variant)])
        for key in ('np', 'time', 'statsFrom', 'sample'):
            if getattr(a, key) is not None:
                spec[key] = getattr(a, key)
        if not 0 <= spec['statsFrom'] < spec['time']:
            raise UsageError('-statsFrom must lie in [0, -time)')
        nx = int(variant_setting(bed, variant, 'nx'))
        ny = int(variant_setting(bed, variant, 'ny'))
        dt = variant_setting(bed, variant, 'deltaT')
        own_dt = dict(spec.get('deltaT', {}), **given_dt)
        # a seeded sweep (the reference study's statistics): every run has
        # a seed, the adaptive step unless -deltaT gives one, and each
        # completed run's result is kept with the report
        seeded = 'seeded' in spec
        keep = os.path.join(a.out, 'runs') if seeded else None
        for model in a.models:
            mdt = own_dt.get(model, None if seeded else dt)
            for n_p in spec['np']:
                if not seeded:
                    runs.append(sweep.Run(
                        a.runs, bed, variant, nx, ny, model, n_p,
                        spec['time'], spec['statsFrom'], spec['sample'], mdt,
                        a.ranks, suffix='' if mdt == dt else '-dt%g' % mdt))
                    continue
                for seed in (a.seeds if n_p in spec['seeded']
                             else a.seeds[:1]):
                    runs.append(sweep.Run(
                        a.runs, bed, variant, nx, ny, model, n_p,
                        spec['time'], spec['statsFrom'], spec['sample'], mdt,
                        a.ranks, suffix='' if mdt is None else '-dt%g' % mdt,
                        seed=seed, keep=keep, heights=spec['heights']))
        if not a.noStability:
            t = a.stabilityTime
            for model in a.models:
                for n_p in spec['np']:
                    runs.append(sweep.Run(a.runs, bed, variant, 2*nx, 2*ny,
                                          model, n_p, t, t/2, t/2, dt/2,
                                          a.ranks, profiles=False, keep=keep))
                    if own_dt.get(model, None if seeded else dt) != dt:
                        # and at the variant's time step on the sweep grid
                        runs.append(sweep.Run(a.runs, bed, variant, nx, ny,
                                              model, n_p, t, t/2, t/2, dt,
                                              a.ranks, profiles=False,
                                              keep=keep))

    if any(r.kept_file for r in runs) and a.bed not in REFERENCE_BEDS:
        # a seeded bed sweep: the cheapest runs first (the largest n_p), the
        # stability map's last, so that a chunk completes as many runs as it
        # can (only completed runs are kept for a continuation elsewhere)
        runs.sort(key=lambda r: (not r.want_profiles, -r.n_p, r.seed or 0))
    todo = [r for r in runs if not r.done()]
    for run in todo:
        run.side_by_side = a.jobs     # recorded in the run's result
    print('validation: %d runs, %d done before, %d to run%s, %d side by side, '
          '%d rank(s) each; raw runs in %s'
          % (len(runs), len(runs) - len(todo), len(todo),
             ' (-reportOnly: none now)' if a.reportOnly else '', a.jobs,
             a.ranks, a.runs), flush=True)
    if a.remeasure:
        again = sum(r.remeasure() for r in runs)
        print('validation: -remeasure: %d completed run(s) measured again from '
              'their folders' % again, flush=True)
    if a.reportOnly or a.remeasure:
        todo = []
    interrupted = sweep.run_all(todo, a.jobs, a.hours)

    results = [r.result() for r in runs if r.done()]
    missing = [r.label() for r in runs if not r.done()]
    left = len(missing)
    settings = dict(variant=variant, models=a.models, ranks=a.ranks,
                    jobs=a.jobs, cores=os.cpu_count(), bed=a.bed)
    if a.bed in REFERENCE_BEDS:
        tutorial = sweep.tutorial_dir(a.bed)
        # a -case copy is named by its folder, the tutorials by their path
        settings['case'] = (os.path.basename(tutorial) if a.case else
                            'tutorials/' + sweep.TUTORIALS[a.bed])
    if results and a.bed in REFERENCE_BEDS:
        try:
            reference.write(results, a.out, settings)
            if a.exponentOf:
                reference.write_exponent(a.out, [os.path.abspath(d)
                                                 for d in a.exponentOf])
            if a.referenceOf:
                reference.write_np1(a.out, [os.path.abspath(d)
                                            for d in a.referenceOf])
            if a.timestepOf:
                reference.write_timestep(a.out, [os.path.abspath(d)
                                                 for d in a.timestepOf])
            else:       # the equal-error table of this folder's own runs
                reference.write_equal_error(a.out, reference.step_rows(a.out))
        except ValueError as e:     # no n_p = 1 run yet
            print('validation: no report yet: %s' % e)
            results = []
    elif results:
        sweepreport.write(results, a.out, settings)
    if results:
        print('validation: report in %s (report.md, CSV, PNG) over %d '
              'completed runs' % (a.out, len(results)))
    if left:
        # named, so that a folder kept with fewer seeds of one n_p (one
        # n_p 1 seed) says what it lacks
        print('validation: %d run(s) not completed (%s%s); the same command '
              'continues them' % (left, ', '.join(missing[:4]),
                                  ', ...' if left > 4 else ''))
    return 130 if interrupted else 0
