"""Named coordinate frames (docs/frames.md) against independent constructions: basis changes
written from the letters in NumPy, C_w R C_b^T in NumPy, SciPy's Rotation for quaternions, the
published maps of Unity's ROS-TCP-Connector, mavros and Blender's glTF exporter, and closed
forms for the ecosystem Euler numbers. Hard cases: identity, half turns, gimbal lock, left-handed
frames, float32; bad input names what is wrong."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import gimbal
from conftest import SEED

# Each letter in east-north-up coordinates (forward = north, left = west: docs/frames.md).
ENU_VECTOR = {
    "E": (1, 0, 0), "R": (1, 0, 0), "W": (-1, 0, 0), "L": (-1, 0, 0),
    "N": (0, 1, 0), "F": (0, 1, 0), "S": (0, -1, 0), "B": (0, -1, 0),
    "U": (0, 0, 1), "D": (0, 0, -1),
}


def letters_matrix(letters):
    """Columns: the frame's axes in ENU coordinates."""
    return np.array([ENU_VECTOR[c] for c in letters], float).T


def basis_from_letters(a, b):
    return letters_matrix(b).T @ letters_matrix(a)


def random_rotations(n, seed=SEED):
    return Rotation.random(n, random_state=seed).as_matrix()


def test_frames_lists_the_presets_with_handedness():
    f = gimbal.frames()
    expected = {"enu": ("ENU", "right"), "ned": ("NED", "right"), "flu": ("FLU", "right"),
                "frd": ("FRD", "right"), "rdf": ("RDF", "right"), "rub": ("RUB", "right"),
                "unity": ("RUF", "left"), "unreal": ("FRU", "left"),
                "blender": ("LBU", "right"), "gltf": ("LUF", "right")}
    for name, (letters, hand) in expected.items():
        assert f[name]["letters"] == letters
        assert f[name]["handedness"] == hand
        assert "references" in f[name]["source"]
        det = np.linalg.det(letters_matrix(letters))
        assert (det > 0) == (hand == "right")
    e = gimbal.ecosystems()
    assert e["ros"]["frames"] == "ENU:FLU" and e["ros"]["seq"] == "xyz"
    assert e["px4"]["frames"] == "NED:FRD" and e["px4"]["scalar_first"]
    assert e["unity"]["seq"] == "zxy" and e["unity"]["degrees"]


def test_basis_change_every_preset_pair():
    f = gimbal.frames()
    for a in f:
        for b in f:
            C = gimbal.basis_change(a, b)
            np.testing.assert_array_equal(C, basis_from_letters(f[a]["letters"], f[b]["letters"]))
    np.testing.assert_array_equal(gimbal.basis_change("enu", "ned"),
                                  [[0, 1, 0], [1, 0, 0], [0, 0, -1]])
    # Blender -> glTF: (x, y, z) -> (x, z, -y); ROS -> Unity: (x, y, z) -> (-y, z, x).
    np.testing.assert_array_equal(gimbal.basis_change("blender", "gltf") @ [1, 2, 3], [1, 3, -2])
    np.testing.assert_array_equal(gimbal.basis_change("flu", "unity") @ [1, 2, 3], [-2, 3, 1])


@pytest.mark.parametrize("src,dst", [("enu:flu", "ned:frd"), ("ros", "unity"),
                                     ("unreal", "ros"), ("opencv", "opengl"),
                                     ("enu:rdf", "ned:rub"), ("blender", "gltf"),
                                     ("unity", "unreal")])
def test_change_frame_matrices_quaternions_poses(src, dst):
    rng = np.random.default_rng(SEED)
    Cw, Cb = frame_changes(src, dst)
    R = random_rotations(24).reshape(4, 6, 3, 3)
    R2 = gimbal.change_frame(R, src, dst)
    np.testing.assert_allclose(R2, Cw @ R @ Cb.T, atol=1e-15)
    assert np.allclose(np.linalg.det(R2), 1)
    np.testing.assert_allclose(gimbal.change_frame(R2, dst, src), R, atol=1e-15)
    # Quaternions: the same rotation as the matrix path (SciPy as the reference).
    q = Rotation.from_matrix(R.reshape(-1, 3, 3)).as_quat()
    q2 = gimbal.change_frame(q, src, dst)
    ref = Rotation.from_matrix((Cw @ R @ Cb.T).reshape(-1, 3, 3)).as_quat()
    dots = np.abs(np.sum(q2 * ref, axis=-1))
    np.testing.assert_allclose(dots, 1, atol=1e-14)
    q2w = gimbal.change_frame(q[:, [3, 0, 1, 2]], src, dst, scalar_first=True)
    np.testing.assert_allclose(q2w[:, [1, 2, 3, 0]], q2, atol=1e-15)
    # Poses: R' = C_w R C_b^T, t' = C_w t.
    T = np.tile(np.eye(4), (24, 1, 1))
    T[:, :3, :3] = R.reshape(-1, 3, 3)
    T[:, :3, 3] = rng.uniform(-5, 5, (24, 3))
    T2 = gimbal.change_frame(T, src, dst)
    np.testing.assert_allclose(T2[:, :3, :3], Cw @ T[:, :3, :3] @ Cb.T, atol=1e-15)
    np.testing.assert_allclose(T2[:, :3, 3], T[:, :3, 3] @ Cw.T, atol=1e-15)
    np.testing.assert_array_equal(T2[:, 3], np.tile([0, 0, 0, 1], (24, 1)))


def frame_changes(src, dst):
    def pair(s):
        if s in gimbal.ecosystems():
            w, b = gimbal.ecosystems()[s]["frames"].split(":")
            return w, b
        if ":" in s:
            return tuple(s.split(":"))
        return s, s
    (aw, ab), (bw, bb) = pair(src), pair(dst)
    return gimbal.basis_change(aw, bw), gimbal.basis_change(ab, bb)


def test_float32_stays_float32():
    R = random_rotations(5).astype(np.float32)
    out = gimbal.change_frame(R, "ros", "px4")
    assert out.dtype == np.float32
    Cw, Cb = frame_changes("ros", "px4")
    np.testing.assert_allclose(out, Cw @ R @ Cb.T, atol=1e-6)


def test_unity_ros_tcp_connector_quaternion_rule():
    # ROS-TCP-Connector FLU.ConvertToRUF(q) = (-q.y, q.z, q.x, -q.w), x y z w (references [23]).
    q = Rotation.random(100, random_state=SEED).as_quat()
    x, y, z, w = q.T
    connector = np.stack([-y, z, x, -w], axis=-1)
    ours = gimbal.change_frame(q, "flu", "unity")
    np.testing.assert_allclose(ours, -connector, atol=1e-16)  # the same rotation, w kept
    np.testing.assert_allclose(ours[:, 3], w)


def test_mavros_enu_ned_aircraft_baselink():
    # mavros: q_ned_frd = NED_ENU_Q * q_enu_flu * AIRCRAFT_BASELINK_Q (references [24]),
    # NED_ENU_Q = rpy(pi, 0, pi/2), AIRCRAFT_BASELINK_Q = rpy(pi, 0, 0).
    ned_enu = Rotation.from_euler("xyz", [np.pi, 0, np.pi / 2])
    aircraft = Rotation.from_euler("xyz", [np.pi, 0, 0])
    q = Rotation.random(50, random_state=SEED + 1)
    ref = (ned_enu * q * aircraft).as_quat()
    ours = gimbal.change_frame(q.as_quat(), "enu:flu", "ned:frd")
    np.testing.assert_allclose(np.abs(np.sum(ours * ref, axis=-1)), 1, atol=1e-14)


def test_hard_cases_identity_half_turns_and_a_4x4_of_quaternions():
    np.testing.assert_array_equal(gimbal.change_frame([0, 0, 0, 1], "flu", "unity"), [0, 0, 0, 1])
    half = np.eye(4)  # four quaternions (rep='quat'): half turns about x, y, z and the identity
    out = gimbal.change_frame(half, "flu", "unity", rep="quat")
    Cw, Cb = frame_changes("flu", "unity")
    for k in range(4):
        ref = Rotation.from_matrix(Cw @ Rotation.from_quat(half[k]).as_matrix() @ Cb.T).as_quat()
        assert abs(abs(np.dot(out[k], ref)) - 1) < 1e-15
    # Read as a pose by default: the identity pose stays the identity when world and body
    # change alike.
    np.testing.assert_array_equal(gimbal.change_frame(np.eye(4), "flu", "unity"), np.eye(4))


def test_change_frame_euler_closed_forms():
    # ROS (roll, pitch, yaw) -> PX4 (roll, -pitch, pi/2 - yaw), away from gimbal lock.
    rng = np.random.default_rng(SEED)
    a = np.column_stack([rng.uniform(-3, 3, 50), rng.uniform(-1.5, 1.5, 50), rng.uniform(-3, 3, 50)])
    out = gimbal.change_frame_euler(a, "ros", "px4")
    np.testing.assert_allclose(out[:, 0], a[:, 0], atol=1e-12)
    np.testing.assert_allclose(out[:, 1], -a[:, 1], atol=1e-12)
    d = np.angle(np.exp(1j * (out[:, 2] - (np.pi / 2 - a[:, 2]))))
    np.testing.assert_allclose(d, 0, atol=1e-12)
    # A level ROS body with yaw psi has Unity y = 90 - psi degrees (ENU: Unity z = north).
    yaw = np.radians([-170.0, 0.0, 30.0, 90.0])
    u = gimbal.change_frame_euler(np.column_stack([0 * yaw, 0 * yaw, yaw]), "ros", "unity")
    d = (u[:, 1] - (90 - np.degrees(yaw)) + 180) % 360 - 180
    np.testing.assert_allclose(d, 0, atol=1e-10)
    np.testing.assert_allclose(u[:, [0, 2]], 0, atol=1e-10)
    # Unity gimbal lock (x = 90): the rotation survives the round trip (SciPy "zxy" = extrinsic
    # z-x-y, angles in that order).
    lock = gimbal.change_frame_euler([90.0, 30.0, 20.0], "unity", "unity")
    R1 = Rotation.from_euler("zxy", [20.0, 90.0, 30.0], degrees=True).as_matrix()
    R2 = Rotation.from_euler("zxy", [lock[2], lock[0], lock[1]], degrees=True).as_matrix()
    np.testing.assert_allclose(R1, R2, atol=1e-12)


@pytest.mark.parametrize("frm,to,phrase", [
    ("enu:ffu", "ned:frd", "lie on the same line"),
    ("enu:fqu", "ned:frd", "unknown letter 'q'"),
    ("enu:flu", "feu", "mixes body letters"),
    ("unity:flu", "ned:frd", "source frames mix handedness"),
    ("enu:flu", "enu:unity", "would be a reflection"),
    ("enu:flu:x", "ned:frd", "more than one ':'"),
])
def test_bad_frames_raise_with_the_reason(frm, to, phrase):
    with pytest.raises(ValueError, match=phrase):
        gimbal.change_frame(np.eye(3), frm, to)


def test_bad_input_shapes_and_values():
    with pytest.raises(ValueError, match=r"\(\.\.\., 3, 3\), quaternions"):
        gimbal.change_frame(np.zeros(5), "ros", "px4")
    with pytest.raises(ValueError, match="rep"):
        gimbal.change_frame(np.eye(3), "ros", "px4", rep="euler")
    with pytest.raises(ValueError):
        gimbal.change_frame(np.diag([1.0, 1.0, -1.0]), "ros", "px4")  # a reflection as input
    with pytest.raises(ValueError, match="not a frame"):
        gimbal.basis_change("enu", "xyz")
    with pytest.raises(ValueError, match="ecosystem"):
        gimbal.change_frame_euler([0, 0, 0], "ros", "gazebo")


def test_class_change_frame_matches_the_function():
    """Rotation.change_frame and RigidTransform.change_frame (gimbal's extra on the SciPy
    classes) give what gimbal.change_frame gives on the arrays, and ENU:FLU -> NED:FRD of a
    body at (1, 2, 3) facing east is the closed form: t' = (2, 1, -3), R' = Rz(90 deg)."""
    from gimbal import RigidTransform, Rotation

    rng = np.random.default_rng(7)
    r = Rotation.random(20, rng=rng)
    got = r.change_frame("enu:flu", "ned:frd").as_matrix()
    ref = gimbal.change_frame(r.as_matrix(), "enu:flu", "ned:frd")
    np.testing.assert_allclose(got, ref, atol=1e-15)
    tf = RigidTransform.from_components([1.0, 2.0, 3.0], Rotation.identity())
    out = tf.change_frame("enu:flu", "ned:frd").as_matrix()
    expect = np.array([[0, -1, 0, 2], [1, 0, 0, 1], [0, 0, 1, -3], [0, 0, 0, 1]], dtype=float)
    np.testing.assert_allclose(out, expect, atol=1e-15)
    # Back again is the identity change.
    back = tf.change_frame("enu:flu", "ned:frd").change_frame("ned:frd", "enu:flu")
    np.testing.assert_allclose(back.as_matrix(), tf.as_matrix(), atol=1e-15)
    with pytest.raises(ValueError):
        r.change_frame("enu:flu", "enu:fru")  # a left-handed body in a right-handed world
