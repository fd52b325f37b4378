"""Cross-check against transforms3d for its own spellings 'sxyz' (static = extrinsic) and
'rzyx' (rotating = intrinsic), which gimbal accepts as conventions."""

import numpy as np
import pytest
from transforms3d import euler as t3d

import gimbal
from conftest import angle_diff, random_rotations


@pytest.mark.parametrize("axes", ["sxyz", "rzyx", "szxz", "rzxz", "syxz", "rxyz"])
def test_euler_to_matrix_and_back_match_transforms3d(axes, rng):
    R = random_rotations(rng, 200)
    for M in R:
        ours = gimbal.matrix_to_euler(M, axes)
        theirs = np.array(t3d.mat2euler(M, axes))
        M_t3d = t3d.euler2mat(*theirs, axes)
        np.testing.assert_allclose(gimbal.euler_to_matrix(theirs, axes), M_t3d, atol=1e-14, rtol=0)
        if np.abs(np.cos(ours[1]) if axes[1] != axes[3] else np.sin(ours[1])) > 1e-3:
            assert angle_diff(ours, theirs).max() <= 1e-12, (axes, ours, theirs)
    angles = rng.uniform(-np.pi, np.pi, size=(50, 3))
    ours = gimbal.euler_to_matrix(angles, axes)
    for a, M in zip(angles, ours):
        np.testing.assert_allclose(M, t3d.euler2mat(*a, axes), atol=1e-14, rtol=0)
        q = gimbal.euler_to_quaternion(a, axes, scalar_first=True)
        qt = t3d.euler2quat(*a, axes)  # w, x, y, z
        assert min(np.abs(q - qt).max(), np.abs(q + qt).max()) <= 1e-14
