"""gimbal.identify: samples made by SciPy (from_euler / as_quat) with the angle order, unit,
transpose and quaternion layout applied here, for every hypothesis of the space; the calls it
prints are run and must reproduce the printed angles."""

import itertools

import numpy as np
import pytest
import transforms3d  # noqa: F401  (used by the calls that are run)
from scipy.spatial.transform import Rotation

import gimbal

SEQUENCES = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
CONVENTIONS = SEQUENCES + [s.lower() for s in SEQUENCES]
POSITIONS = list(itertools.permutations(range(3)))
FULL_PRECISION_RESIDUAL = 1e-12  # the accuracy required for full-precision numbers


def generic_angles(rng, seq, n):
    """Letter-order angles away from 0, +-pi and the sequence's gimbal lock."""
    proper = seq[0].lower() == seq[2].lower()
    outer = rng.uniform(0.3, 2.8, (n, 2)) * rng.choice([-1, 1], (n, 2))
    middle = rng.uniform(0.3, 2.8, n) if proper else rng.uniform(0.3, 1.25, n) * rng.choice([-1, 1], n)
    return np.column_stack([outer[:, 0], middle, outer[:, 1]])


def space(kind):
    for seq in CONVENTIONS:
        for pos in POSITIONS:
            for deg in (False, True):
                for transposed in (False, True):
                    if kind == "matrix":
                        yield dict(seq=seq, pos=pos, deg=deg, transposed=transposed, order=None, jpl=None)
                    else:
                        for order in ("wxyz", "xyzw"):
                            for jpl in (False, True):
                                yield dict(seq=seq, pos=pos, deg=deg, transposed=transposed, order=order, jpl=jpl)


def make_samples(h, t, kind):
    """What software following hypothesis h prints for letter-order angles t (N, 3), radians."""
    built = Rotation.from_euler(h["seq"], t)
    given = built.inv() if h["transposed"] else built  # the angles describe R^T
    printed = np.empty_like(t)
    printed[:, list(h["pos"])] = np.degrees(t) if h["deg"] else t  # printed[pos[i]] = t[i]
    if kind == "matrix":
        return given.as_matrix(), printed
    q = given.as_quat()  # x y z w, Hamilton
    if h["jpl"]:  # a JPL quaternion has the components of the Hamilton quaternion of R^T
        q = q * [-1, -1, -1, 1]
    if h["order"] == "wxyz":
        q = np.roll(q, 1, axis=1)
    return q, printed


def is_member(m, h, kind):
    same = (m.convention == h["seq"] and m.position == tuple(h["pos"]) and m.degrees == h["deg"]
            and m.transposed == h["transposed"])
    if kind == "quaternion":
        same = same and m.quaternion_order == h["order"] and m.jpl == h["jpl"]
    return same


def in_group(group, h, kind):
    return any(is_member(m, h, kind) for m in group.members)


def round_to(x, decimals):
    return np.round(x, decimals) if decimals else x


@pytest.mark.parametrize("kind", ["matrix", "quaternion"])
@pytest.mark.parametrize("decimals", [None, 4, 6, 9])
def test_every_hypothesis_is_found_first(kind, decimals, rng):
    # Full precision: one sample; printed to 4, 6, 9 decimals: two samples (one sample printed
    # to few digits can lie within the tolerance of a coincidence of two hypotheses, which the
    # next test shows is then reported).
    n = 1 if decimals is None else 2
    worst = 0.0
    for h in space(kind):
        t = generic_angles(rng, h["seq"], n)
        rot, printed = make_samples(h, t, kind)
        result = gimbal.identify(round_to(rot, decimals), round_to(printed, decimals), decimals=decimals)
        assert result.matched, (h, result)
        assert in_group(result[0], h, kind), (h, result[0], list(result))
        worst = max(worst, result[0].residual)
        if decimals is None:
            assert result[0].residual <= FULL_PRECISION_RESIDUAL, h
        assert result[0].worst_ratio <= 1.0
    print(f"{kind}, decimals {decimals}: worst residual of the true group {worst:.3g} rad")


@pytest.mark.parametrize("kind", ["matrix", "quaternion"])
def test_one_printed_sample_fits_or_says_it_is_ambiguous(kind, rng):
    for h in space(kind):
        t = generic_angles(rng, h["seq"], 1)
        rot, printed = make_samples(h, t, kind)
        result = gimbal.identify(np.round(rot, 4), np.round(printed, 4), decimals=4)
        truth = [g for g in result if in_group(g, h, kind)]
        assert truth, (h, result)
        if truth[0] is not result[0] and not in_group(result[0], h, kind):
            assert result.samples[0].fitting_alone > 1 and result.samples[0].degenerate


def run_call(code, rot, kind):
    """Runs a printed Python call with the names it uses bound to the sample."""
    env = {"np": np, "Rotation": Rotation, "gimbal": gimbal, "transforms3d": transforms3d}
    if kind == "matrix":
        env["R"] = np.asarray(rot)
    else:
        env.update({f"p{k}": float(rot[k]) for k in range(4)})
    return np.asarray(eval(code, env), dtype=float)


def same_rotation_under(h, printed_a, printed_b):
    """Angle between the rotations that hypothesis h builds from two printed triples."""
    def build(p):
        t = np.asarray(p)[list(h.position)]
        return Rotation.from_euler(h.convention, t, degrees=h.degrees)
    return (build(printed_a).inv() * build(printed_b)).magnitude()


@pytest.mark.parametrize("kind", ["matrix", "quaternion"])
def test_printed_calls_reproduce_the_printed_angles(kind, rng):
    # For a spread of hypotheses the SciPy, gimbal Python and transforms3d calls of the first
    # group are run; their triple must rebuild the same rotation under the group's hypothesis
    # (the angles themselves too for SciPy and gimbal, whose ranges the generator respects).
    hyps = list(space(kind))
    for k in rng.choice(len(hyps), 60, replace=False):
        h = hyps[k]
        t = generic_angles(rng, h["seq"], 1)
        rot, printed = make_samples(h, t, kind)
        group = gimbal.identify(rot, printed)[0]
        for lib in ("SciPy", "gimbal Python", "transforms3d"):
            got = run_call(group.calls[lib], rot[0], kind).reshape(3)
            assert same_rotation_under(group.hypothesis, got, printed[0]) < 1e-12, (lib, group.calls[lib])
            if lib != "transforms3d":
                assert np.allclose(got, printed[0], atol=1e-9 * (180 if h["deg"] else 1)), (lib, group.calls[lib], got)


def test_equivalent_readings_share_a_group(rng):
    h = dict(seq="ZYX", pos=(0, 1, 2), deg=False, transposed=False, order="xyzw", jpl=False)
    rot, printed = make_samples(h, generic_angles(rng, "ZYX", 1), "quaternion")
    result = gimbal.identify(rot, printed)
    assert len(result) == 1
    members = {(m.convention, m.position, m.transposed, m.jpl) for m in result[0].members}
    assert members == {("ZYX", (0, 1, 2), False, False), ("xyz", (2, 1, 0), False, False),
                       ("ZYX", (0, 1, 2), True, True), ("xyz", (2, 1, 0), True, True)}
    assert any("getEulerYPR" in s for s in result[0].named_software)


def test_unrelated_pairs_give_no_match(rng):
    for _ in range(100):
        rot = Rotation.random(random_state=rng.integers(1 << 31))
        angles = rng.uniform(-3, 3, 3)
        for r in (rot.as_matrix(), rot.as_quat()):
            result = gimbal.identify(r, angles)
            assert not result.matched and len(result) == 0
            assert result.best_residual > 1e-6 and result.nearest


def test_degenerate_samples_are_flagged():
    result = gimbal.identify(np.eye(3), [0, 0, 0])
    assert len(result) == 288 and "near_identity" in result.samples[0].degenerate
    assert result.advice
    zyx = Rotation.from_euler("ZYX", [0.5, 0.3, 0.0])
    result = gimbal.identify(zyx.as_matrix(), [0.5, 0.3, 0.0])
    assert "zero_angle" in result.samples[0].degenerate and len(result) > 1
    lock = Rotation.from_euler("ZYX", [0.5, np.pi / 2, 0.2])
    result = gimbal.identify(lock.as_matrix(), [0.5, np.pi / 2, 0.2])
    assert "gimbal_lock" in result.samples[0].degenerate
    half_turn = Rotation.from_euler("ZYX", [np.pi, 0, 0])
    assert "near_180_deg" in gimbal.identify(half_turn.as_matrix(), [np.pi, 0, 0]).samples[0].degenerate
    generic = Rotation.from_euler("ZYX", [0.5, -0.7, 1.2])
    result = gimbal.identify(generic.as_matrix(), [0.5, -0.7, 1.2])
    assert result.samples[0].degenerate == [] and len(result) == 1 and result.advice == []


def test_two_well_chosen_samples_narrow_to_one_group():
    a = [0.5, 0.3, 0.0]
    b = [0.0, -0.4, 0.9]
    R = Rotation.from_euler("ZYX", [a, b]).as_matrix()
    assert len(gimbal.identify(R[0], a)) > 1 and len(gimbal.identify(R[1], b)) > 1
    both = gimbal.identify(R, [a, b])
    assert len(both) == 1 and both[0].hypothesis.convention == "ZYX" and both[0].hypothesis.letter_order


def test_known_facts_and_auto_decimals():
    q = Rotation.from_euler("xyz", [10, 20, 30], degrees=True).as_quat()
    printed = [10, 20, 30]
    result = gimbal.identify(np.round(q, 4), printed, decimals="auto", unit="deg", quaternion_order="xyzw", jpl=False)
    assert result.matched and all(m.degrees and m.quaternion_order == "xyzw" and not m.jpl
                                  for g in result for m in g.members)
    assert result.samples[0].tolerance > 1e-4  # from the 4 decimals of the quaternion
    with pytest.raises(ValueError, match="not a unit quaternion: norm 0.99995"):  # taken at full precision
        gimbal.identify(np.round(q, 4), printed)


def test_bad_input_raises_with_what_and_where():
    with pytest.raises(ValueError, match="rotations: expected shape"):
        gimbal.identify(np.zeros(5), [0, 0, 0])
    with pytest.raises(ValueError, match="angles: expected shape"):
        gimbal.identify(np.eye(3), [0, 0])
    bad = np.stack([np.eye(3), np.diag([1.0, 1.0, -1.0])])
    with pytest.raises(ValueError, match="sample 2: the matrix is not a rotation"):
        gimbal.identify(bad, [[0, 0, 0], [0, 0, 0]])
    with pytest.raises(ValueError, match="not a unit quaternion"):
        gimbal.identify([1.0, 0.2, 0, 0], [0, 0, 0])
    with pytest.raises(ValueError, match="unit must be"):
        gimbal.identify(np.eye(3), [0, 0, 0], unit="grad")
