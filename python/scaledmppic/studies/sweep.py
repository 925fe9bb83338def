# -----------------------------------------------------------------------------
# scaledMPPICFoam: the n_p sweep of validation/Allrun - the runs, what each
# run measured, and the deviation of each method's profiles (Eq. 44).
#
# A run is one tutorial case (tutorials/bubblingBed<N>, or referenceBed for
# bed 'reference') with one n_p, one scaling model, one grid and optionally
# one packedBed seed, made and run by the tutorial's own Allrun (-noPlots),
# in <runs>/<bed>-<variant>-<nx>x<ny>/<model>-np<n_p>[-seed<S>]. When it
# ends, result.json holds what it measured (and is copied to the keep
# folder, if the sweep gives one: a sweep continued on another machine
# finds it there); a run with result.json is never
# repeated, a run folder without it (the sweep was stopped) is continued
# from its last written time (the solver's startFrom latestTime; the
# solver's writeInProgress flag moves a half-written time aside). A run
# asked to stop (request_stop: the sweep's time budget or Ctrl-C) is ended
# right after its next regular write has completed, so that nothing is
# lost and the continued run keeps the write times (and the snapshots) of
# an uninterrupted one; it has no result.json and is continued next time.
#
# Outcome: ok; failed (what the divergence guard named: over-packed, the
# gas Courant number, non-finite fields, mass lost, with its time; or the bed
# lost: its solids thrown above the bed, see LOST_SHARE); crashed (the
# solver ended otherwise, with the last written time).
# Needs numpy (Debian's python3). License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import concurrent.futures
import json
import os
import re
import shutil
import signal
import subprocess
import threading
import time

import numpy as np

from .. import bedstats
from .. import deviation as dv
from .. import foamcase as fc
from .. import runmeasures
from . import bubblingcheck
from ..foamio import (case_setting, time_dirs, cumulative_over_parts,
                    dict_number, read_dat_parts, read_verdict)

from .. import ROOT
SOLVER = 'scaledMPPICFoam'
CONTINUED = '// sweep: continued from the last written time'
WRITE_FLAG = 'writeInProgress'   # the solver's flag (solverControls)
# A run that did not stop but whose bed is gone: more than LOST_SHARE of its
# time-averaged solids above LOST_HEIGHT static bed heights (measured on bed
# 1 quick, 1-3 s: healthy beds 0, the classic method sprayed by its stress
# noise at n_p 2000 0.118); a bed that expands more when healthy says how
# high in its caseSettings (lostHeight: the reference bed at 2 U_mf)
LOST_SHARE, LOST_HEIGHT = 0.05, 1.2
# what a seeded run keeps of validation/bubblingCheck's tracking
BUBBLE_FIGURES = ('snapshots', 'snapshot_interval_s', 'pair_stride',
                  'bubbles_per_snapshot',
                  'pairs_with_rising_bubble', 'snapshot_pairs',
                  'bubble_diameter_median', 'rise_velocity_median',
                  'rising_bubbles', 'rising_bubbles_per_s',
                  'rising_share_central_half', 'bubbling')
TUTORIALS = {'1': 'bubblingBed1', '2': 'bubblingBed2',
             'reference': 'referenceBed', 'referenceWide': 'referenceBedWide'}


# A run's scaling model by name: none, similarity, or power-m<M> for the
# power model at the exponent M (-models power:M): the name is the run's
# folder and its results' method, so that runs of different exponents do
# not collide
POWER_PREFIX = 'power-m'


def power_label(exponent):
    """The run name of the power model at this exponent (power-m0.5)."""
    return '%s%g' % (POWER_PREFIX, exponent)


def scaling_model(label):
    """(scalingModel of the case, its exponent or None) of a run's model
    name: none 0, similarity 1, power-m<M> M, power the case's own."""
    if label.startswith(POWER_PREFIX):
        return 'power', float(label[len(POWER_PREFIX):])
    return label, dict(none=0.0, similarity=1.0).get(label)


def tutorial_dir(bed):
    """The tutorial case of a bed ('1', '2', 'reference' or
    'referenceWide'; an absolute path in TUTORIALS stands for itself)."""
    return os.path.join(ROOT, 'tutorials', TUTORIALS[bed])


def bed_tag(bed):
    """bed1, bed2, reference: the bed in folder and file names."""
    return 'bed' + bed if bed.isdigit() else bed


class Run:
    """One case of the sweep."""

    def __init__(self, runs, bed, variant, nx, ny, model, n_p, end_time,
                 stats_from, sample, delta_t, ranks=1, profiles=True,
                 suffix='', seed=None, keep=None, heights=None,
                 prepare=None, tag=''):
        self.bed, self.variant, self.nx, self.ny = bed, variant, nx, ny
        # prepare(case): a further change of a new case (the grid study's
        # drag); tag: what it changed, in the run's label
        self.prepare, self.tag = prepare, tag
        self.model, self.n_p, self.ranks = model, n_p, ranks
        self.seed = seed                 # packedBedDict seed (None: the case's)
        self.heights = heights           # more lateral profiles (m), if any
        self.end_time, self.stats_from = end_time, stats_from
        self.sample, self.delta_t = sample, delta_t
        self.want_profiles = profiles    # false: a stability run
        self.side_by_side = None         # runs of the call (its -jobs)
        self.grid = '%dx%d' % (nx, ny)
        # the blocks of the copied case's mesh (named unless one block)
        self.mesh = fc.mesh_blocks(tutorial_dir(bed))
        folder = os.path.join('%s-%s-%s%s' % (bed_tag(bed), variant, self.grid,
                                              fc.mesh_tag(self.mesh)),
                              '%s-np%d%s%s' % (model, n_p, suffix,
                                               '' if seed is None
                                               else '-seed%d' % seed))
        self.case = os.path.join(runs, folder)
        self.result_file = os.path.join(self.case, 'result.json')
        # the small result kept with the report (committed)
        self.kept_file = (os.path.join(keep, folder, 'result.json')
                          if keep else None)
        self.stopping = threading.Event()
        self.finished = threading.Event()

    def label(self):
        return 'bed %s %s %s%s %s%s n_p %d%s deltaT %s' % (
            self.bed, self.variant, self.grid,
            '' if self.mesh == 'single' else ' ' + self.mesh, self.model,
            ' ' + self.tag if self.tag else '', self.n_p,
            '' if self.seed is None else ' seed %d' % self.seed,
            'adaptive' if self.delta_t is None else '%g' % self.delta_t)

    def _found(self):
        """The run's result.json (in the run folder or kept), read, or None.
        A result of the same folder made for another window is refused, so
        that a call with another -time or -statsFrom never reuses it
        silently (a stability run takes any result that ran at least as
        far)."""
        for f in (self.result_file, self.kept_file):
            if f and os.path.exists(f):
                with open(f) as fh:
                    res = json.load(fh)
                self._check_window(f, res)
                return res
        return None

    def _check_window(self, path, res):
        end, start = res.get('end_time'), res.get('stats_from')
        if end is None:
            return
        if self.want_profiles:
            same = (abs(end - self.end_time) < 1e-9 and start is not None
                    and abs(start - self.stats_from) < 1e-9)
        else:
            same = end >= self.end_time - 1e-9
        if not same:
            raise SystemExit(
                'validation: %s was made for %g s with averages from %g s, '
                'and this call asks %s for %g s from %g s: give another '
                'report folder (-out) or -runs, or remove that result'
                % (path, end, start if start is not None else float('nan'),
                   self.label(), self.end_time, self.stats_from))

    def done(self):
        return self._found() is not None

    def result(self):
        """The run's result.json, with the role the sweep gives it now (a
        completed sweep run may serve the stability map: its simulated time
        is in the result)."""
        res = self._found()
        res['role'] = 'sweep' if self.want_profiles else 'stability'
        return res

    # ------------------------------------------------------------ running
    def _make(self):
        shutil.copytree(tutorial_dir(self.bed), self.case)
        settings = os.path.join(self.case, 'system', 'caseSettings')
        for key, value in (('nx', self.nx), ('ny', self.ny),
                           ('deltaT', self.delta_t),
                           ('endTime', self.end_time),
                           ('statsStart', self.stats_from),
                           ('writeInterval', self.sample)):
            if value is None:       # deltaT: the variant's first step
                continue
            subprocess.run(['foamDictionary', '-entry', '%s/%s' % (self.variant, key),
                            '-set', str(value), settings], check=True,
                           stdout=subprocess.DEVNULL)
        if self.seed is not None:
            subprocess.run(['foamDictionary', '-entry', 'seed', '-set',
                            str(self.seed),
                            os.path.join(self.case, 'system', 'packedBedDict')],
                           check=True, stdout=subprocess.DEVNULL)
        # a given step is fixed; None: the tutorial's adaptive step
        subprocess.run(['foamDictionary', '-entry', 'adjustTimeStep', '-set',
                        'yes' if self.delta_t is None else 'no', settings],
                       check=True, stdout=subprocess.DEVNULL)
        model, exponent = scaling_model(self.model)
        if model == 'power' and exponent is not None:
            subprocess.run(['foamDictionary', '-entry',
                            'subModels/powerCoeffs/exponent', '-set',
                            repr(exponent), os.path.join(
                                self.case, 'constant', 'cloudProperties')],
                           check=True, stdout=subprocess.DEVNULL)
        if self.prepare:
            self.prepare(self.case)

    def _shell(self, command, log):
        """Run command in the case with bash, appending to log; returns the
        exit code and the CPU seconds of its processes (bash's times). Its
        own session: a Ctrl-C at the sweep reaches the sweep alone, which
        stops the run cleanly (request_stop)."""
        cpu_file = os.path.join(self.case, '.cpu')
        script = '%s >> %s 2>&1; rc=$?; times > .cpu; exit $rc' % (command, log)
        rc = subprocess.run(['bash', '-c', script], cwd=self.case,
                            start_new_session=True).returncode
        cpu = 0.0
        try:
            # the second line: the children's user and system time, XmY.Zs
            line = open(cpu_file).read().splitlines()[1]
            for m, s in re.findall(r'(\d+)m([\d.]+)s', line):
                cpu += 60*float(m) + float(s)
        except (OSError, IndexError):
            pass
        return rc, cpu

    def _written(self):
        """The latest written time of the case (of processor0 in parallel)
        and whether a write is still in progress (the solver's flag). A time
        counts once it holds a field file: the cloud writes its uniform/
        folder during the step, before the solver flags the write."""
        dirs = [self.case] + [os.path.join(self.case, d)
                              for d in os.listdir(self.case)
                              if d.startswith('processor')]
        times = [float(t) for d in dirs for t in time_dirs(d)
                 if any(e.is_file() for e in os.scandir(os.path.join(d, t)))]
        busy = any(os.path.exists(os.path.join(d, WRITE_FLAG)) for d in dirs)
        return max(times, default=0.0), busy

    def request_stop(self):
        """Ask the run to end at its next completed write (from any thread;
        returns at once): a watcher thread waits for a time newer than the
        latest one now, with no write in progress, then ends the solver
        (SIGTERM); the run is continued from that time next time."""
        if self.stopping.is_set():
            return
        self.stopping.set()

        def watch():
            before = None
            while not self.finished.wait(1.0):
                pids = solver_processes(self.case)
                if not pids:
                    continue            # not up yet (or ending anyway)
                latest, busy = self._written()
                if before is None:
                    before = latest
                elif latest > before and not busy:
                    for pid in pids:
                        try:
                            os.kill(pid, signal.SIGTERM)
                        except OSError:
                            pass
        threading.Thread(target=watch, daemon=True).start()

    def execute(self):
        """Make (or continue) and run the case, then measure it. Returns the
        result, or None when the run was stopped before its end time."""
        try:
            return self._execute()
        finally:
            self.finished.set()

    def _execute(self):
        started = time.time()
        if self.stopping.is_set():
            return None
        resumed = os.path.isdir(self.case)
        running = solver_processes(self.case) if resumed else []
        if running:
            raise RuntimeError('%s: a solver still runs in %s (pid %s): let '
                               'it end or kill it, then continue the sweep'
                               % (self.label(), self.case,
                                  ', '.join(map(str, running))))
        if resumed and not fc.has_run(self.case):
            shutil.rmtree(self.case)       # stopped before its first write
            resumed = False
        if not resumed:
            self._make()
            args = ['./Allrun', '-' + self.variant, '-np', str(self.n_p),
                    '-model', scaling_model(self.model)[0],
                    '-ranks', str(self.ranks),
                    '-noPlots']
            rc, cpu = self._shell(' '.join(args), 'log.Allrun')
        else:
            if self.ranks > 1:
                cmd = 'mpirun -np %d %s -parallel' % (self.ranks, SOLVER)
            else:
                cmd = SOLVER
            with open(os.path.join(self.case, 'log.' + SOLVER), 'a') as f:
                f.write('\n' + CONTINUED + '\n')
            rc, cpu = self._shell(cmd, 'log.' + SOLVER)
            if self.ranks > 1:
                self._shell('reconstructPar -newTimes', 'log.reconstructPar')
        if not os.path.exists(os.path.join(self.case, 'log.' + SOLVER)):
            # the case was never run (set-up failed): not a result
            log = os.path.join(self.case, 'log.Allrun')
            tail = open(log, errors='replace').read()[-1500:] \
                if os.path.exists(log) else ''
            raise RuntimeError('%s: the solver did not start (exit code %d); '
                               'see %s:\n%s' % (self.label(), rc, log, tail))
        # CPU of the parts stopped by the sweep before (a part killed
        # otherwise has none)
        cpu_before = os.path.join(self.case, '.cpuBefore')
        if os.path.exists(cpu_before):
            cpu += float(open(cpu_before).read())
        res = self.measure(rc)
        if res['outcome'] == 'crashed' and self.stopping.is_set():
            with open(cpu_before, 'w') as f:   # stopped: continued next time
                f.write('%.1f\n' % cpu)
            return None
        res['elapsed_s'] = time.time() - started
        res['cpu_s'] = cpu
        res['resumed'] = resumed
        # what this run shared the machine with (the call that ended it)
        res['side_by_side'] = self.side_by_side
        res['cores'] = os.cpu_count()
        self.save(res)
        if self.kept_file:
            prune_clouds(self.case)
        return res

    def save(self, res):
        """result.json in the run folder and, if kept, with the report."""
        res['seed'] = self.seed
        for path in (self.result_file, self.kept_file):
            if path:
                os.makedirs(os.path.dirname(path), exist_ok=True)
                with open(path, 'w') as f:
                    json.dump(res, f, indent=1)

    # ---------------------------------------------------------- measuring
    def measure(self, rc):
        """What the run measured, from what its function objects wrote
        (postProcessing/divergenceGuard: the verdict; bedMonitor: parcels,
        wall time, steps) and its time folders."""
        times = [t for t in time_dirs(self.case) if float(t) > 0]
        last = float(times[-1]) if times else 0.0
        res = dict(bed=self.bed, variant=self.variant, grid=self.grid,
                   mesh_blocks=self.mesh, model=self.model, n_p=self.n_p,
                   ranks=self.ranks,
                   end_time=self.end_time, stats_from=self.stats_from,
                   delta_t=self.delta_t, last_time=last,
                   role='sweep' if self.want_profiles else 'stability')
        verdict = read_verdict(self.case) or {}
        if verdict.get('outcome') == 'failed':
            res.update(outcome='failed', fail_time=float(verdict['time']),
                       reason=verdict.get('message', '').rstrip('.'))
        elif rc == 0 and verdict.get('outcome') == 'ok' \
                and reached_end(last, self.end_time, self.delta_t):
            res.update(outcome='ok', fail_time=None, reason='')
        else:
            res.update(outcome='crashed', fail_time=last,
                       reason='exit code %d' % rc)
        cost = solver_cost(self.case)
        res.update(parcels=cost['parcels'], wall_s=cost['wall_s'])
        simulated = (res['fail_time'] if res['outcome'] != 'ok'
                     else self.end_time) or 0.0
        res['wall_per_simulated_s'] = (res['wall_s']/simulated
                                       if simulated > 0 else None)
        res['steps'] = cost['steps']
        # the window ends at the last written time: a fixed step that does
        # not divide the end time ends within half a step of it
        end = last if res['outcome'] == 'ok' else self.end_time
        if res['outcome'] == 'ok':
            try:
                high = dict_number(os.path.join(self.case, 'system',
                                                'caseSettings'), 'lostHeight')
            except ValueError:
                high = LOST_HEIGHT
            lost = solids_above(self.case, self.snapshots(end), high)
            res['solids_above'] = lost
            if lost > LOST_SHARE:
                res.update(outcome='failed', fail_time=self.end_time,
                           reason='bed lost: %.0f%% of the solids above %g '
                           'static bed heights' % (100*lost, high))
        if res['outcome'] == 'ok' and self.want_profiles:
            try:
                res.update(self.profiles(end))
            except ValueError as e:      # too few snapshots to average
                res['profile_error'] = str(e)
        if res['outcome'] == 'ok' and self.want_profiles and self.heights:
            try:
                res.update(runmeasures.measure(self.case, self.stats_from,
                                               end, self.heights))
            except ValueError as e:
                res['measure_error'] = str(e)
            # the tracked bubbles of the window's snapshots
            try:
                b = bubblingcheck.tracked(self.case, self.stats_from, end)
                res['bubbles'] = {k: b[k] for k in BUBBLE_FIGURES}
            except (ValueError, OSError) as e:
                res['bubbles_error'] = str(e)
        return res

    def remeasure(self):
        """Measure a completed run again from its case folder (after a
        change of what is measured), keeping what only its execution knew
        (wall clock, CPU, what ran beside it). False if the case is gone."""
        if not (self.done() and os.path.isdir(self.case)):
            return False
        old = self.result()
        rc = 0 if old['outcome'] != 'crashed' else 1
        res = self.measure(rc)
        for key in ('elapsed_s', 'cpu_s', 'resumed', 'side_by_side', 'cores'):
            res[key] = old.get(key)
        self.save(res)
        return True

    def snapshots(self, end):
        """The written times in the statistics window, up to end."""
        return [t for t in time_dirs(self.case, self.stats_from, end)
                if float(t) > 0]

    def profiles(self, end):
        """Axial eps_s and lateral eps_s, v_p at the profile height over the
        statistics window up to end, each with its noise (halves of the
        window), from the case's fieldAverage (which averages from
        statsStart, the window's start, every step)."""
        prof = bedstats.AxialProfiles(self.case)
        mean, noise = prof.averaged(self.stats_from, end)
        out = dict(z=prof.z.tolist(), axial=mean.tolist(),
                   axial_noise=noise.tolist(), snapshots=len(self.snapshots(end)),
                   averaging='fieldAverage')
        out.update(lateral_profiles(self.case, self.stats_from, end))
        return out


def add_bubbles(run):
    """A completed run's result with validation/bubblingCheck's verdict and
    median bubble diameter, measured once, while the run's folder is there,
    and saved into the result (bubbling None: the check gave no figures)."""
    res = run.result()
    res.pop('role', None)
    if res.get('bubbling') is not None or not os.path.isdir(run.case):
        return res
    out = os.path.join(run.case, 'bubbling.json')
    subprocess.run([os.path.join(ROOT, 'validation', 'bubblingCheck'),
                    '-case', run.case, '-json', out],
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    if os.path.exists(out):
        b = json.load(open(out))
        res['bubbling'] = bool(b.get('bubbling'))
        res['bubble_diameter_median'] = b.get('bubble_diameter_median')
    else:
        res['bubbling'] = None          # too few snapshots to say
    run.save(res)
    return res


def reached_end(last, end_time, delta_t):
    """Whether a run whose last written time is last reached end_time: the
    adaptive step lands on it; a fixed step that does not divide it ends
    within half a step of it (OpenFOAM's Time stops at end - deltaT/2)."""
    tolerance = 0.5*delta_t if delta_t else 0.0
    return abs(last - end_time) <= tolerance + 1e-9


def budget_error(jobs, hours):
    """What is wrong with a call's -jobs and -hours (a sentence for
    argparse's error), or None."""
    if jobs < 1:
        return '-jobs needs a positive whole number (runs side by side)'
    if hours is not None and not hours > 0:
        return '-hours needs a positive number of hours (e.g. 2 or 0.5)'
    return None


def run_all(todo, jobs, hours=None):
    """Run the runs todo, jobs at a time, printing each start and end with
    the time left. hours: the call's budget, after which (as after a
    Ctrl-C or SIGTERM) no new run starts and the running ones end after
    their next write (they are continued by the next call); a second Ctrl-C
    ends them at once. Returns the signals that stopped the call (empty
    when it ran through or its budget ran out)."""
    lock = threading.Lock()
    started = time.time()
    count = [0]
    stop = threading.Event()
    active = []                 # the runs started by this call
    interrupted = []            # the signal that stopped the sweep

    def stop_all(why):
        """No new run; the running ones end after their next write."""
        with lock:
            if stop.is_set():
                return
            stop.set()
            print('validation: %s: the running runs stop at their next '
                  'written time; no new run starts' % why, flush=True)
            for r in active:
                r.request_stop()

    def on_signal(signum, frame):
        if stop.is_set() and signum == signal.SIGINT:
            print('validation: second Ctrl-C: the runs end now (continued '
                  'from their last written time)', flush=True)
            for r in active:
                for pid in solver_processes(r.case):
                    os.kill(pid, signal.SIGKILL)
            return
        interrupted.append(signum)
        stop_all('stopped by signal %d' % signum)

    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)
    timer = None
    if hours is not None:
        timer = threading.Timer(3600*hours, stop_all,
                                ('the budget of %g h is spent' % hours,))
        timer.daemon = True
        timer.start()

    def one(run):
        with lock:
            if stop.is_set():
                return None
            active.append(run)
            print('start %s in %s' % (run.label(), run.case), flush=True)
        res = run.execute()
        if res is None:
            with lock:
                print('stopped %s at its last written time; continued by the '
                      'next call' % run.label(), flush=True)
            return None
        with lock:
            count[0] += 1
            spent = time.time() - started
            left = spent/count[0]*(len(todo) - count[0])
            what = res['outcome'] + ('' if res['outcome'] == 'ok' else
                                     ' at %s s: %s' % (res['fail_time'],
                                                       res['reason']))
            print('[%d/%d] %s: %s; %d parcels, solver %.0f s%s; sweep %.0f s,'
                  ' about %.0f s left'
                  % (count[0], len(todo), run.label(), what, res['parcels'],
                     res['wall_s'], ' (continued)' if res['resumed'] else '',
                     spent, left), flush=True)
        return res

    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        futures = [pool.submit(one, r) for r in todo]
        # the main thread waits in short steps so that signals reach it
        while not all(f.done() for f in futures):
            time.sleep(0.5)
        for f in futures:
            f.result()          # an exception of a run ends the sweep here
    if timer:
        timer.cancel()
    return interrupted


def solver_cost(case):
    """What the solver spent, from bedMonitor's tables (each run part, a
    continued run starts one, has its own): the initial parcels, the wall
    time (the sum of each part's last figure), the steps and the latest
    time reached."""
    parts = [p for p in read_dat_parts(case, 'bedMonitor') if p.get('Time')]
    return dict(parcels=int(parts[0]['parcels'][0]) if parts else 0,
                wall_s=float(cumulative_over_parts(case, 'bedMonitor',
                                                   'wallTime')[0]),
                steps=sum(len(p['Time']) for p in parts),
                last_time=float(parts[-1]['Time'][-1]) if parts else 0.0)


def prune_clouds(case):
    """Remove the parcels of every written time but the last (a completed
    run's fields stay for measuring again; n_p = 1 of the reference bed
    writes 20 MB of parcels every 0.05 s)."""
    dirs = [case] + [os.path.join(case, d) for d in os.listdir(case)
                     if d.startswith('processor')]
    for d in dirs:
        for t in time_dirs(d)[:-1]:
            shutil.rmtree(os.path.join(d, t, 'lagrangian'), ignore_errors=True)


def solver_processes(case):
    """Pids of the solver processes (any rank) working in case."""
    real, out = os.path.realpath(case), []
    for pid in os.listdir('/proc'):
        if not pid.isdigit():
            continue
        try:
            if os.readlink('/proc/%s/cwd' % pid) == real and \
                    open('/proc/%s/comm' % pid).read().strip() == SOLVER[:15]:
                out.append(int(pid))
        except OSError:
            continue
    return out


def solids_above(case, tt, heights):
    """The share of the solids, time-averaged over the snapshots tt (time
    folders), above the given multiple of the static bed height
    (packedBedDict)."""
    prof = bedstats.AxialProfiles(case)
    if not tt:
        return 0.0
    m = np.mean([prof.snapshot(t) for t in tt], axis=0)
    static = dict_number(os.path.join(case, 'system', 'packedBedDict'),
                         'bedHeight')
    return float(m[prof.z > heights*static].sum()/max(m.sum(), 1e-300))


def lateral_profiles(case, t0, t1):
    """eps_s and the solids' volume-weighted axial velocity v_p across the
    width at profileHeight over [t0, t1], from fieldAverage's means of
    alpha.air, kinematicCloud:alphas and the solids flux
    (runmeasures.solids_flux_field); noise from the halves of the window."""
    g = bedstats.AxialProfiles(case)
    order = g.row(case_setting(case, 'profileHeight'))
    means = bedstats.WindowMeans(case, t0, t1)
    eps = [1 - m[order] for m in means.halves('alpha.air', g.n)]
    s = [m[order] for m in means.halves('kinematicCloud:alphas', g.n)]
    flux = runmeasures.solids_flux_field(case, means.end)
    su = [m[order, 1] for m in means.halves(flux, g.n)]
    vp = [f/np.maximum(a, 1e-12) for f, a in zip(su, s)]
    return dict(x=g.x.tolist(), lateral_eps=eps[0].tolist(),
                lateral_eps_noise=bedstats.noise([eps[1]], [eps[2]]).tolist(),
                lateral_vp=vp[0].tolist(),
                lateral_vp_noise=bedstats.noise([vp[1]], [vp[2]]).tolist())


# ------------------------------------------------------------- deviations
def method_deviation(results):
    """Eq. 44 over the ok runs of one method and grid, sorted by n_p (the
    smallest the reference): sigma and its noise floor for the axial eps_s
    (over the bed), the lateral eps_s and v_p (across the width), their
    means, and each run's deviation from the reference (Eq. 44 of the pair,
    averaged the same way)."""
    ok = sorted((r for r in results if r['outcome'] == 'ok' and 'axial' in r),
                key=lambda r: r['n_p'])
    if len(ok) < 2:
        return None
    out = dict(n_p=[r['n_p'] for r in ok], reference_n_p=ok[0]['n_p'],
               z=ok[0]['z'], x=ok[0]['x'])
    for key, mask_of in (('axial', dv.bed_mask), ('lateral_eps', None),
                         ('lateral_vp', None)):
        x = [r[key] for r in ok]
        s = [r[key + '_noise'] for r in ok]
        mask = mask_of(x) if mask_of else None
        sig, floor = dv.sigma(x), dv.noise_floor(s)
        out[key] = dict(sigma=sig.tolist(), floor=floor.tolist(),
                        mean=dv.mean_over(sig, mask),
                        floor_mean=dv.mean_over(floor, mask),
                        per_run={r['n_p']: dv.mean_over(
                            dv.sigma([x[0], xi]), mask)
                            for r, xi in zip(ok[1:], x[1:])},
                        per_run_floor={r['n_p']: dv.mean_over(
                            dv.noise_floor([s[0], si]), mask)
                            for r, si in zip(ok[1:], s[1:])})
    return out

def simulated(r):
    """The simulated time a run reached: its end time, or the time it
    failed or crashed at."""
    if r['outcome'] != 'ok' and r.get('fail_time') is not None:
        return r['fail_time']
    return r['end_time']


def machine_share(results):
    """How the runs shared the machine, from their own records (runs of
    older sweeps did not record it)."""
    jobs = sorted(set(r.get('side_by_side') for r in results
                      if r.get('side_by_side')))
    cores = sorted(set(r.get('cores') for r in results if r.get('cores')))
    unknown = sum(1 for r in results if not r.get('side_by_side'))
    parts = []
    if jobs:
        parts.append('%s run(s) side by side on %s cores'
                     % (' or '.join(map(str, jobs)),
                        ' or '.join(map(str, cores)) or '?'))
    if unknown:
        parts.append('%d without a record of what ran beside them' % unknown)
    return '; '.join(parts)
