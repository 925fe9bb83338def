# -----------------------------------------------------------------------------
# The bubbling check (scaledmppic.bubbles, validation/bubblingCheck) on
# synthetic snapshots: it must reject a bed at rest, a noisy bed whose voids
# come and go at random, a void that stays put with a flickering edge, and
# void strips along the walls, and accept a bubble that rises (a slow one
# over pairs of snapshots further apart). (The real bed
# 1 quick run is accepted in tests/test_tutorials.py.)
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import math

import numpy as np
import pytest

from scaledmppic import bubbles

NX, NY, BED = 28, 100, 60       # the quick grid's width, a bed of 60 rows


def bed(rng=None, noise=0.0):
    g = np.zeros((NY, NX))
    g[:BED, :] = 0.55
    if rng is not None:
        g[:BED, :] += noise*rng.standard_normal((BED, NX))
    return np.clip(g, 0, 0.64)


def void(g, row, col, size):
    g[row:row + size, col:col + size] = 0.05
    return g


def test_a_bed_at_rest_does_not_bubble():
    res = bubbles.track([bed() for _ in range(40)])
    assert res['snapshots_with_bubbles'] == 0 and not res['bubbling']
    assert res['rising_bubbles'] == 0 and res['rising_bubbles_per_s'] == 0


def test_a_bed_without_a_surface_has_no_bubble():
    """No row above eps_s 0.2: no bed, not one domain-sized bubble."""
    assert bubbles.find_bubbles(np.full((NY, NX), 0.1)) == []


@pytest.mark.parametrize('stride', [1, 3])
def test_random_voids_do_not_bubble(stride):
    """Noise (eps_s 0.55 +- 0.1) and three 4 x 4 voids a snapshot at random
    places: they meet a void above them by chance, not twice in a row, over
    pairs of consecutive snapshots or of snapshots three apart."""
    rng = np.random.default_rng(7)
    verdicts = []
    for draw in range(20):
        snaps = []
        for _ in range(41):
            g = bed(rng, 0.1)
            for _ in range(3):
                void(g, rng.integers(0, BED - 8), rng.integers(0, NX - 4), 4)
            snaps.append(g)
        res = bubbles.track(snaps, stride=stride)
        assert res['snapshots_with_bubbles'] > 30     # voids were found
        verdicts.append(res['bubbling'])
    assert not any(verdicts), verdicts


@pytest.mark.parametrize('stride', [1, 3])
def test_a_void_that_stays_put_does_not_bubble(stride):
    """A 5 x 5 void at mid-bed whose edge cells flicker (each edge cell of
    a 7 x 7 frame void at random half the time), over pairs of consecutive
    snapshots or of snapshots three apart."""
    rng = np.random.default_rng(3)
    snaps = []
    for _ in range(41):
        g = void(bed(rng, 0.05), 28, 10, 5)
        frame = np.zeros((7, 7), bool)
        frame[[0, -1], :] = frame[:, [0, -1]] = True
        flick = frame & (rng.random((7, 7)) < 0.5)
        g[27:34, 9:16][flick] = 0.05
        snaps.append(g)
    res = bubbles.track(snaps, stride=stride)
    assert res['snapshots_with_bubbles'] == 41
    assert not res['bubbling'] and res['pairs_with_rising_bubble'] <= 4


def test_strips_along_the_walls_are_not_bubbles():
    for col, width in ((0, 1), (0, 2), (NX - 1, 1), (NX - 2, 2)):
        g = bed()
        g[10:40, col:col + width] = 0.05
        assert bubbles.find_bubbles(g) == [], (col, width)
    # a void three cells wide against the right wall is one
    g = bed()
    g[10:16, NX - 3:] = 0.05
    assert len(bubbles.find_bubbles(g)) == 1


def test_rising_bubbles_bubble():
    """A 5 x 5 bubble rising 2 cells per snapshot from the bottom to the
    surface, a new one formed when it erupts, in a noisy bed."""
    rng = np.random.default_rng(5)
    snaps = []
    for k in range(41):
        row = 2 + (2*k) % (BED - 10)
        snaps.append(void(bed(rng, 0.05), row, 12, 5))
    res = bubbles.track(snaps, dt=0.05, cell=0.005)
    print(res)
    assert res['bubbling'] and res['pairs_with_rising_bubble'] >= 30
    assert abs(res['rise_velocity_median'] - 2*0.005/0.05) < 1e-9
    assert abs(res['bubble_diameter_median']
               - np.sqrt(4*25/np.pi)*0.005) < 1e-9
    assert res['rising_share_central_half'] == 1.0
    # two bubbles: the first over snapshots 0-24, the second from 25 on
    assert res['rising_bubbles'] == 2
    assert abs(res['rising_bubbles_per_s'] - 2/(40*0.05)) < 1e-9


def test_a_slow_bubble_counts_over_a_longer_pair():
    """A 5 x 5 bubble rising one cell every second snapshot: between
    consecutive snapshots it rises a cell only in every second pair, never
    twice in a row (not bubbling); paired two intervals apart it rises a
    cell in every pair."""
    rng = np.random.default_rng(9)
    snaps = [void(bed(rng, 0.05), 2 + k//2, 12, 5) for k in range(41)]
    res = bubbles.track(snaps, dt=0.02, cell=0.005)
    assert not res['bubbling'] and res['rise_velocity_median'] is None
    res = bubbles.track(snaps, dt=0.02, cell=0.005, stride=2)
    assert res['bubbling'] and res['pair_stride'] == 2
    assert res['snapshot_pairs'] == 39 and res['pairs_with_rising_bubble'] == 39
    # a cell per 0.04 s; one bubble, seen by each of the two interleaved
    # sequences of pairs
    assert abs(res['rise_velocity_median'] - 0.005/0.04) < 1e-9
    assert res['rising_bubbles'] == 1
    assert abs(res['rising_bubbles_per_s'] - 1/(39*0.02)) < 1e-9


def test_the_stride_makes_a_cell_per_pair_slower_than_small_bubbles():
    """The slowest rise counted is no faster than 0.25 sqrt(g D) of a 3 x 3
    block's D = sqrt(36/pi) = 3.385 cells: on 5 mm cells 0.25 sqrt(9.81 *
    0.016926) = 0.1019 m/s; a cell per 0.05 s (0.1 m/s) is slower, a cell
    per 0.02 s needs three intervals (0.125 m/s for two is faster); on 6.66
    mm cells (bed 2 quick) 0.1176 m/s: three intervals of 0.02 s."""
    assert bubbles.pair_stride(0.05, 0.005) == 1
    assert bubbles.pair_stride(0.02, 0.005) == 3
    assert bubbles.pair_stride(0.04, 0.005) == 2
    assert bubbles.pair_stride(0.02, 2.464/370) == 3
    assert bubbles.pair_stride(1.0, 0.005) == 1


def test_snapshots_too_far_apart_lose_the_bubbles():
    """A smallest bubble (3.385 cells) is paired within 3 + 1.69 cells: on 2
    mm cells 0.1 s apart up to 0.094 m/s, slower than 0.5 sqrt(g D) =
    0.129 m/s; 0.02 s apart, at stride 2, up to 0.234 m/s. A bubble rising
    six cells a snapshot is lost."""
    assert abs(bubbles.pairing_limit(0.1, 0.002, 1) - 0.0938) < 1e-4
    assert abs(bubbles.typical_rise(0.002) - 0.1289) < 1e-4
    assert abs(bubbles.pairing_limit(0.02, 0.002, 2) - 0.2346) < 1e-4
    rng = np.random.default_rng(5)
    snaps = [void(bed(rng, 0.05), 2 + (6*k) % (BED - 10), 12, 5)
             for k in range(41)]
    assert bubbles.track(snaps)['rising_steps'] == 0


def test_red_noise_has_no_1_to_5_hz_peak():
    """AR(1) noise of a 0.15 s memory sampled every 0.05 s has most of its
    power at 1-5 Hz in a short window: against red noise it is no peak; a
    2 Hz oscillation in it is."""
    rng = np.random.default_rng(11)
    n, dt = 200, 0.05
    phi = np.exp(-dt/0.15)
    x = np.zeros(n)
    for k in range(1, n):
        x[k] = phi*x[k - 1] + rng.standard_normal()
    share, p95, _ = bubbles.red_noise_test(x, dt, draws=200)
    assert share < p95
    t = np.arange(n)*dt
    share, p95, p = bubbles.red_noise_test(x + 3*np.sin(2*np.pi*2*t), dt,
                                           draws=200)
    assert share > p95 and p < 0.05


def test_snapshots_of_a_fixed_step_count_as_equally_spaced():
    """Every 0.05 s at a fixed step of 3.29e-4 s lands up to a step late
    (OpenFOAM writes at the first step past each interval): equally spaced,
    at their mean spacing; a missing snapshot is not."""
    from scaledmppic.studies.bubblingcheck import snapshot_spacing
    step = 3.29e-4
    late = [math.ceil(round(k*0.05/step, 9))*step for k in range(40, 61)]
    assert snapshot_spacing(late) == pytest.approx(0.05, rel=0.01)
    assert snapshot_spacing([2.0, 2.05, 2.1]) == pytest.approx(0.05)
    with pytest.raises(ValueError) as e:
        snapshot_spacing([2.0, 2.05, 2.15, 2.2])
    assert 'not equally spaced' in str(e.value)
